#pragma once
/// @file files.h
/// File helpers of the core: a read-only memory map, whole-file reads with a size cap, and
/// atomic writes (temporary file + rename) so an interrupted program never leaves a
/// half-written output behind.

#include <QByteArray>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace tofmpi {

/// Read-only memory map of a whole file. Move-only. Throws Error(InvalidInput) naming the
/// file when it cannot be opened or mapped. An empty file maps to size() == 0.
class MappedFile {
public:
    explicit MappedFile(const std::string& path);
    ~MappedFile();
    MappedFile(MappedFile&& other) noexcept;
    MappedFile& operator=(MappedFile&& other) noexcept;
    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;

    const std::string& path() const { return path_; }
    std::uint64_t size() const { return size_; }
    const std::uint8_t* data() const { return data_; }

private:
    void release() noexcept;
    std::string path_;
    const std::uint8_t* data_ = nullptr;
    std::uint64_t size_ = 0;
};

/// Opens a file (not a folder) for reading: its descriptor (the caller closes it), its size in
/// `size`. Throws Error(InvalidInput) naming the file and the reason.
int openForReading(const std::string& path, std::uint64_t& size);

/// Little-endian loads from a byte pointer (no alignment needed).
std::uint16_t loadU16(const std::uint8_t* p);
std::uint32_t loadU32(const std::uint8_t* p);
std::int32_t loadI32(const std::uint8_t* p);
float loadF32(const std::uint8_t* p);
std::uint64_t loadU64(const std::uint8_t* p);
std::int64_t loadI64(const std::uint8_t* p);
double loadF64(const std::uint8_t* p);

/// Whole file; throws Error(InvalidInput) if missing, unreadable or larger than maxBytes.
QByteArray readWholeFile(const std::string& path, std::int64_t maxBytes);

/// Writes bytes to path through a temporary file in the same folder and a rename; throws
/// Error(Output) naming the file on failure.
void writeFileAtomically(const std::string& path, const QByteArray& bytes);

/// The end of a file written under a temporary name `tmp`: flushes (and syncs) and closes `file`
/// (set to null), then renames it to `path`; on failure removes `tmp` and throws Error(Output)
/// naming `path`. The writers of recordings (.bin, .adcam, MCAP) finish this way.
void finishTemporaryFile(std::FILE*& file, const std::string& tmp, const std::string& path);

/// Creates a folder (and parents); throws Error(Output) if it cannot.
void ensureDirectory(const std::string& path);

} // namespace tofmpi
