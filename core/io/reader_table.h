#pragma once
/// @file reader_table.h
/// The one list of recording readers. Each entry names a format, says how sure it is that some
/// bytes are its own (a content sniffer with a confidence), opens it, and describes it for
/// people. Detection (highest confidence wins), `--format`, `tofmpi info --formats`, the
/// studio's File > Open filter, the man page (from `tofmpi info --help`) and the README's
/// format table are all made from this list.

#include "io/recording.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tofmpi {

/// What a sniffer sees: the memory-mapped start of a file (all of it), or a folder.
struct SniffInput {
    std::string path;
    const std::uint8_t* data = nullptr;
    std::uint64_t size = 0;
    bool isFolder = false;
};

/// Sniffer confidences: a magic number or a self-consistent header beats a size that merely fits.
enum SniffConfidence : int {
    kSniffNo = 0,
    kSniffSizeOnly = 20,  ///< nothing but the file size fits (headerless data)
    kSniffLikely = 60,    ///< header fields are plausible
    kSniffCertain = 100,  ///< a magic number and a consistent header
};

struct ReaderEntry {
    Format format;
    const char* name;        ///< the `--format` name
    const char* title;       ///< what it is, for people ("ToF SDK v5-v6 `.bin` (ADSD3500, ADTF3175)")
    const char* notes;       ///< what it carries and how it is read (markdown)
    std::vector<const char*> extensions; ///< file name patterns for the File > Open filter
    /// How sure the reader is that the input is its own (SniffConfidence); never throws.
    int (*sniff)(const SniffInput& in);
    std::unique_ptr<Recording> (*open)(const std::string& path, const OpenOptions& options);
};

/// The readers, in the order their formats are listed (ties in detection go to the earlier).
const std::vector<ReaderEntry>& readerTable();
/// The entry of a format; throws Error(Usage) for Format::Auto.
const ReaderEntry& readerEntry(Format format);

/// The README's format table (markdown), made from the table.
std::string formatTableMarkdown();
/// The formats as plain text lines ("  adi-bin     ToF SDK v5-v6 .bin ..."), for --help and info.
std::string formatListText();
/// The file name patterns of all readers, for the studio's File > Open filter ("*.bin *.raw ...").
std::string recordingFilePatterns();

} // namespace tofmpi
