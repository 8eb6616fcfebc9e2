#include "io/reader_table.h"

#include "common/error.h"
#include "io/readers.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <sstream>

namespace tofmpi {

namespace {

/// aditof-demo headers say which variant they are; a variant's sniffer claims only its own.
template <Format V>
int sniffAditof(const SniffInput& in)
{
    // Above a ToF SDK .bin (whose 128-byte metadata can look like a short demo header, never
    // the reverse): the order detection always had.
    return !in.isFolder && detail::probeAditofDemo(in.data, in.size) == V ? kSniffLikely + 10 : kSniffNo;
}

template <Format V>
std::unique_ptr<Recording> openAditof(const std::string& path, const OpenOptions& options)
{
    return detail::openAditofDemo(path, options, V);
}

int sniffAdiBin(const SniffInput& in)
{
    return !in.isFolder && detail::probeAdiBin(in.data, in.size) ? kSniffLikely : kSniffNo;
}

int sniffRaw(const SniffInput& in)
{
    int w = 0, h = 0;
    return !in.isFolder && detail::probeRawPlane(in.size, w, h) ? kSniffSizeOnly : kSniffNo;
}

int sniffPng(const SniffInput& in)
{
    if (in.isFolder)
        return QDir(QString::fromStdString(in.path)).entryList({"*.png", "*.PNG"}, QDir::Files).isEmpty()
                   ? kSniffNo
                   : kSniffCertain;
    return detail::probePng(in.data, in.size) ? kSniffCertain : kSniffNo;
}

int sniffAdcam(const SniffInput& in)
{
    if (in.isFolder)
        return kSniffNo;
    const int p = detail::probeAdcam(in.data, in.size);
    return p >= 100 ? kSniffCertain : p > 0 ? kSniffLikely : kSniffNo;
}

int sniffRosBin(const SniffInput& in)
{
    // No magic number, but a header whose first-frame position follows its camera info.
    return !in.isFolder && detail::probeRosBin(in.data, in.size) ? kSniffLikely + 20 : kSniffNo;
}

int sniffRos1Bag(const SniffInput& in)
{
    return !in.isFolder && detail::probeRos1Bag(in.data, in.size) ? kSniffCertain : kSniffNo;
}

int sniffRos2Bag(const SniffInput& in)
{
    if (in.isFolder)
        return detail::isRos2BagFolder(in.path) ? kSniffCertain : kSniffNo;
    if (QFileInfo(QString::fromStdString(in.path)).fileName() == "metadata.yaml") // the bag, picked by its metadata
        return detail::isRos2BagFolder(QFileInfo(QString::fromStdString(in.path)).absolutePath().toStdString())
                   ? kSniffCertain
                   : kSniffNo;
    return detail::probeDb3(in.data, in.size) ? kSniffLikely : kSniffNo; // any SQLite file
}

int sniffMcap(const SniffInput& in)
{
    return !in.isFolder && detail::probeMcap(in.data, in.size) ? kSniffCertain : kSniffNo;
}

int sniffInterleaved(const SniffInput& in)
{
    // Above a headerless plane (whose sizes never coincide with these): 5 bytes a pixel.
    return !in.isFolder && detail::probeInterleaved(in.data, in.size) ? kSniffSizeOnly + 5 : kSniffNo;
}

int sniffFsf(const SniffInput& in)
{
    return !in.isFolder && detail::probeFsf(in.data, in.size) ? kSniffCertain : kSniffNo;
}

int sniffViewerRaw(const SniffInput& in)
{
    // Below the aditof-demo headers, whose 12-byte variant has the same shape and claims its
    // own sizes (640x960, 640x480) first.
    return !in.isFolder && detail::probeViewerRaw(in.data, in.size) ? kSniffLikely + 5 : kSniffNo;
}

int sniffPcd(const SniffInput& in)
{
    return !in.isFolder && detail::probePcd(in.data, in.size) ? kSniffCertain : kSniffNo;
}

} // namespace

const std::vector<ReaderEntry>& readerTable()
{
    static const std::vector<ReaderEntry> table = {
        {Format::AdiBin, "adi-bin", "ToF SDK v5-v6 `.bin` (ADSD3500, ADTF3175)",
         "128-byte metadata per frame, re-read every frame; depth, AB, confidence, XYZ planes by their "
         "flags; radial depth",
         {"*.bin"}, sniffAdiBin, detail::openAdiBin},
        {Format::Adcam, "adcam", "libaditof / ADCAM `.adcam` (ADSD3100, ADSD3030, ADTF3066)",
         "records scanned (a recording never stopped opens); header variants by size (664, 668 rotation, 832 "
         "RGBD); depth, AB, confidence; intrinsics from the header (binning, crop, rational distortion); the "
         "frame header in the AB plane; rotated frames; radial depth",
         {"*.adcam"}, sniffAdcam, detail::openAdcam},
        {Format::RosBin, "ros-bin", "ADI ROS `.bin` video (adi_3dtof_adtf31xx, floor detector, safety bubble)",
         "versions 1-4; camera info K, D (8 or 16), R, P; per-frame timestamps; depth and AB (confidence v3, "
         "XYZ v4); radial depth",
         {"*.bin"}, sniffRosBin, detail::openRosBin},
        {Format::Ros1Bag, "ros1-bag", "ROS 1 bag (`aditof_roscpp`, ADTF31xx driver, Pico Zense, any driver)",
         "the bag's own index, never a full read; bz2/lz4 chunks; depth `sensor_msgs/Image` mono16/16UC1 (mm) or "
         "32FC1 (m), or an organized PointCloud2 (`--topic` picks one); its CameraInfo (plumb_bob, "
         "rational_polynomial); AB/IR beside it; rgba8 refused",
         {"*.bag"}, sniffRos1Bag, detail::openRos1Bag},
        {Format::Ros2Bag, "ros2-bag", "rosbag2 (a folder with `metadata.yaml`, or a `.db3`)",
         "sqlite3 storage through libsqlite3 (the messages table is the index; zstd per message), or mcap storage "
         "(split files read as one); CDR messages; topics as for ROS 1 bags",
         {"metadata.yaml", "*.db3"}, sniffRos2Bag, detail::openRos2Bag},
        {Format::Mcap, "mcap", "MCAP (rosbag2's mcap storage, Foxglove)",
         "read through its summary and message indexes (a file without them is scanned once); zstd and lz4 "
         "chunks; CDR or ROS 1 messages; topics as for ROS 1 bags",
         {"*.mcap"}, sniffMcap, detail::openMcap},
        {Format::Fsf, "fsf", "FSF (ToF viewer v2.1-v4.1 `_XYZ.fsf`)",
         "the frame offset table is the index; depth from the RADIAL stream (else DEPTH = Z), AB from ACTIVE_BR; "
         "streams found by their type, not their order; no intrinsics in the file; raw-only files refused",
         {"*.fsf"}, sniffFsf, detail::openFsf},
        {Format::ViewerRaw, "viewer-raw", "ToF viewer `.raw` (ADIToFGUI v2.1-v4.3)",
         "12-byte header {height, width, requested frames}; AB, then depth; radial depth; a recording stopped early "
         "opens what it holds",
         {"*.raw"}, sniffViewerRaw, openAditof<Format::ViewerRaw>},
        {Format::AditofA0, "aditof-a0", "aditof-demo v1.x (12-byte header, depth + IR)", "640x960 block per frame",
         {"*.bin", "*.raw"}, sniffAditof<Format::AditofA0>, openAditof<Format::AditofA0>},
        {Format::AditofA0Depth, "aditof-a0-depth", "aditof-demo v2.0.0 (12-byte header, depth only)", "",
         {"*.bin", "*.raw"}, sniffAditof<Format::AditofA0Depth>, openAditof<Format::AditofA0Depth>},
        {Format::AditofA1a, "aditof-a1a", "aditof-demo v2.0.1 (77-byte header)", "intrinsics in the header",
         {"*.bin", "*.raw"}, sniffAditof<Format::AditofA1a>, openAditof<Format::AditofA1a>},
        {Format::AditofA1b, "aditof-a1b", "aditof-demo v3.x (86-byte header)",
         "depth, IR (+ RGB); intrinsics in the header; Z depth, already undistorted", {"*.bin", "*.raw"},
         sniffAditof<Format::AditofA1b>, openAditof<Format::AditofA1b>},
        {Format::RawPlane, "raw", "headerless planes",
         "`--width --height --type depth\\|ab\\|confidence\\|xyz`; a single plane of a known sensor size is "
         "recognised",
         {"*.raw", "*.bin"}, sniffRaw, detail::openRawPlanes},
        {Format::PngFolder, "png", "16-bit PNG depth images (a file or a folder)",
         "one channel, or the reference dataset's 3-channel layout", {"*.png"}, sniffPng, detail::openPngFolder},
        {Format::Pcd, "pcd", "PCD (ascii, binary, binary_compressed)",
         "organized, or unorganized with `--width --height`", {"*.pcd"}, sniffPcd, detail::openPcd},
        {Format::Interleaved, "interleaved", "ADSD3500 interleaved depth/confidence/AB dumps (no header)",
         "3-5 bytes a pixel (`--packing`, default 16-8-16), size from the file or `--width --height`; radial "
         "depth; the sample dumps' 32 px AB displacement undone (`--ab-shift`)",
         {"*.bin", "*.raw"}, sniffInterleaved, detail::openInterleaved},
    };
    return table;
}

const ReaderEntry& readerEntry(Format format)
{
    for (const ReaderEntry& e : readerTable())
        if (e.format == format)
            return e;
    throwUsageError("no reader for format '" + formatName(format) + "'");
}

std::string formatTableMarkdown()
{
    std::ostringstream os;
    os << "| format | `--format` | notes |\n|---|---|---|\n";
    for (const ReaderEntry& e : readerTable())
        os << "| " << e.title << " | `" << e.name << "` |" << (*e.notes ? " " : "") << e.notes << " |\n";
    return os.str();
}

std::string formatListText()
{
    std::size_t width = 0;
    for (const ReaderEntry& e : readerTable())
        width = std::max(width, std::string(e.name).size());
    std::ostringstream os;
    for (const ReaderEntry& e : readerTable()) {
        std::string title = e.title;
        title.erase(std::remove(title.begin(), title.end(), '`'), title.end());
        os << "  " << e.name << std::string(width + 2 - std::string(e.name).size(), ' ') << title << "\n";
    }
    return os.str();
}

std::string recordingFilePatterns()
{
    std::vector<std::string> patterns;
    for (const ReaderEntry& e : readerTable())
        for (const char* x : e.extensions)
            if (std::find(patterns.begin(), patterns.end(), x) == patterns.end())
                patterns.push_back(x);
    std::string s;
    for (std::size_t i = 0; i < patterns.size(); ++i)
        s += (i ? " " : "") + patterns[i];
    return s;
}

Format detectFormat(const std::string& path)
{
    const QFileInfo fi(QString::fromStdString(path));
    if (!fi.exists())
        throwInputError(path, "no such file or folder");
    SniffInput in;
    in.path = path;
    std::unique_ptr<MappedFile> file;
    if (fi.isDir()) {
        in.isFolder = true;
    } else {
        file = std::make_unique<MappedFile>(path);
        in.data = file->data();
        in.size = file->size();
        if (in.size == 0)
            throwInputError(path, "file is empty");
    }
    const ReaderEntry* best = nullptr;
    int bestScore = kSniffNo;
    for (const ReaderEntry& e : readerTable()) {
        const int score = e.sniff(in);
        if (score > bestScore)
            best = &e, bestScore = score;
    }
    if (best)
        return best->format;
    if (in.isFolder)
        throwInputError(path, "folder holds no recording (PNG depth images are read from folders)");
    throwInputError(path, "unknown recording format (" + std::to_string(in.size) +
                              " bytes); force one with --format (" + formatNames() + ")");
}

std::unique_ptr<Recording> openRecording(const std::string& path, const OpenOptions& options)
{
    const Format f = options.format == Format::Auto ? detectFormat(path) : options.format;
    return readerEntry(f).open(path, options);
}

} // namespace tofmpi
