// FSF files: the header and the stream table are parsed at open time, the frame offset table is
// the index (checked against the file, never the frames themselves), and a frame is read from
// its offset by walking its streams.

#include "io/fsf.h"

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"

#include <QByteArray>

#include <opencv2/core.hpp>

#include <cstring>
#include <sstream>

namespace tofmpi {

namespace {

struct FsfStream {
    std::uint32_t systemId = 0, type = 0, channel = 0, bytesPerPixel = 0, rows = 0, cols = 0;
    std::uint32_t optionalHeaderBytes = 0, commentBytes = 0, compression = 0;
    std::uint64_t offsetInFrame = 0; ///< of its stream header, from the frame's start
    std::uint64_t dataBytes() const { return std::uint64_t(bytesPerPixel) * rows * cols; }
    std::uint64_t recordBytes() const { return kFsfStreamHeaderBytes + optionalHeaderBytes + commentBytes + dataBytes(); }
    std::string describe() const
    {
        return fsfStreamTypeName(type) + " " + fsfChannelName(channel) + " " + std::to_string(cols) + "x" +
               std::to_string(rows);
    }
};

/// The first stream of type `t`, or -1.
int findStream(const std::vector<FsfStream>& streams, FsfStreamType t)
{
    for (std::size_t i = 0; i < streams.size(); ++i)
        if (streams[i].type == std::uint32_t(t))
            return int(i);
    return -1;
}

/// Where the preferred depth stream is: radial first (the viewer's "DEPTH" stream), then the
/// filtered radial, then Z (the viewer's Z stream is the one its bug cuts in half).
int pickDepthStream(const std::vector<FsfStream>& streams)
{
    for (FsfStreamType t : {FsfStreamType::Radial, FsfStreamType::RadialFilt, FsfStreamType::Depth})
        if (const int i = findStream(streams, t); i >= 0)
            return i;
    return -1;
}

/// One channel of a stream's data as CV_32F (integers as they are; negative values of signed
/// depth are invalid and become 0 when `clampNegative`).
cv::Mat asFloat(const FsfStream& s, const std::uint8_t* p, bool clampNegative)
{
    const int rows = int(s.rows), cols = int(s.cols);
    int cvType = -1;
    switch (FsfChannel(s.channel)) {
    case FsfChannel::U8: cvType = CV_8UC1; break;
    case FsfChannel::S8: cvType = CV_8SC1; break;
    case FsfChannel::U16: cvType = CV_16UC1; break;
    case FsfChannel::S16: cvType = CV_16SC1; break;
    case FsfChannel::S32: cvType = CV_32SC1; break;
    case FsfChannel::F32: cvType = CV_32FC1; break;
    case FsfChannel::F64: cvType = CV_64FC1; break;
    default: break;
    }
    cv::Mat out;
    if (cvType < 0) { // u32, u64, s64: no OpenCV type; converted one by one
        out.create(rows, cols, CV_32FC1);
        for (int i = 0; i < rows * cols; ++i) {
            const std::uint8_t* q = p + std::size_t(i) * s.bytesPerPixel;
            out.at<float>(i / cols, i % cols) =
                s.channel == std::uint32_t(FsfChannel::U32)   ? float(loadU32(q))
                : s.channel == std::uint32_t(FsfChannel::U64) ? float(loadU64(q))
                                                              : float(std::int64_t(loadU64(q)));
        }
    } else {
        cv::Mat raw(rows, cols, cvType);
        std::memcpy(raw.data, p, std::size_t(s.dataBytes()));
        raw.convertTo(out, CV_32F);
    }
    if (clampNegative)
        cv::max(out, 0.0f, out);
    cv::patchNaNs(out, 0);
    return out;
}

} // namespace

std::string fsfStreamTypeName(std::uint32_t type)
{
    static const char* names[] = {"UNKNOWN",      "RAW",           "ACTIVE_BR",     "PHASE",  "X",
                                  "Y",            "DEPTH",         "RGB",           "RAW_NORM", "RAW_REAL",
                                  "RAW_IMAG",     "RAW_REAL_FILT", "RAW_IMAG_FILT", "RADIAL", "RADIAL_FILT",
                                  "COMMON_MODE",  "CONF",          "VARIANCE",      "REFLECTIVITY"};
    return type < std::size(names) ? names[type] : "type " + std::to_string(type);
}

std::string fsfChannelName(std::uint32_t channel)
{
    static const char* names[] = {"", "u8", "s8", "u16", "s16", "u32", "s32", "u64", "s64", "float", "double"};
    return channel >= 1 && channel < std::size(names) ? names[channel] : "format " + std::to_string(channel);
}

std::uint32_t fsfChannelBytes(std::uint32_t channel)
{
    static const std::uint32_t bytes[] = {0, 1, 1, 2, 2, 4, 4, 8, 8, 4, 8};
    return channel < std::size(bytes) ? bytes[channel] : 0;
}

namespace detail {

namespace {

class FsfRecording final : public Recording {
public:
    FsfRecording(const std::string& path, const OpenOptions& options) : file_(path)
    {
        info_.path = path;
        info_.format = Format::Fsf;
        info_.bytes = file_.size();
        const std::uint8_t* b = file_.data();
        const std::uint64_t size = file_.size();
        auto fail = [&](std::uint64_t offset, const std::string& problem) {
            throwInputError(path, "byte offset " + std::to_string(offset) + ": " + problem);
        };
        if (size < kFsfFileHeaderBytes || loadU32(b + 4) != kFsfMagic)
            throwInputError(path, "not an FSF file (no \"FSF\" magic at byte offset 4, or shorter than its 48-byte header)");
        const std::uint16_t major = loadU16(b + 8), minor = loadU16(b + 10);
        if (major != 1)
            fail(8, "FSF version " + std::to_string(major) + "." + std::to_string(minor) + " (known: 1.x)");
        if (minor != 1)
            info_.warnings.push_back(path + ": FSF version 1." + std::to_string(minor) + " (written: 1.1); read as 1.1");
        const std::uint32_t sizes[3] = {loadU32(b + 12), loadU32(b + 16), loadU32(b + 20)};
        const std::uint32_t expected[3] = {kFsfFileHeaderBytes, kFsfStreamInfoBytes, kFsfStreamHeaderBytes};
        static const char* what[3] = {"file header", "stream info", "stream header"};
        for (int i = 0; i < 3; ++i)
            if (sizes[i] != expected[i])
                fail(12 + 4 * std::uint64_t(i), std::string(what[i]) + " size " + std::to_string(sizes[i]) + " (FSF 1.1: " +
                                                    std::to_string(expected[i]) + ")");
        const std::uint32_t optBytes = loadU32(b + 24), commentBytes = loadU32(b + 28);
        const std::uint64_t tableAt = loadU64(b + 32);
        const std::uint32_t nFrames = loadU32(b + 40), nStreams = loadU32(b + 44);
        if (nStreams == 0 || nStreams > 64)
            fail(44, std::to_string(nStreams) + " streams (1 to 64 expected)");
        const std::uint64_t infosEnd = kFsfFileHeaderBytes + kFsfStreamInfoBytes * std::uint64_t(nStreams);
        if (size < infosEnd)
            fail(kFsfFileHeaderBytes, "the " + std::to_string(nStreams) + " stream infos need " + std::to_string(infosEnd) +
                                          " bytes, the file has " + std::to_string(size));
        if (loadU32(b) != infosEnd)
            info_.warnings.push_back(path + ": the header size at byte offset 0 is " + std::to_string(loadU32(b)) +
                                     ", not 48 + 36 x " + std::to_string(nStreams) + "; the stream table read as counted");
        std::uint64_t frameBytes = 0;
        std::ostringstream list;
        for (std::uint32_t i = 0; i < nStreams; ++i) {
            const std::uint8_t* p = b + kFsfFileHeaderBytes + kFsfStreamInfoBytes * i;
            const std::uint64_t at = kFsfFileHeaderBytes + kFsfStreamInfoBytes * std::uint64_t(i);
            FsfStream s;
            s.systemId = loadU32(p), s.type = loadU32(p + 4), s.channel = loadU32(p + 8), s.bytesPerPixel = loadU32(p + 12);
            s.rows = loadU32(p + 16), s.cols = loadU32(p + 20), s.optionalHeaderBytes = loadU32(p + 24);
            s.commentBytes = loadU32(p + 28), s.compression = loadU32(p + 32);
            const std::string name = "stream " + std::to_string(i) + " (" + fsfStreamTypeName(s.type) + ")";
            if (fsfChannelBytes(s.channel) == 0)
                fail(at + 8, name + ": unknown channel format " + std::to_string(s.channel));
            if (s.bytesPerPixel != fsfChannelBytes(s.channel))
                fail(at + 12, name + ": " + std::to_string(s.bytesPerPixel) + " bytes per pixel for " +
                                  fsfChannelName(s.channel) + " data");
            if (s.rows < 16 || s.cols < 16 || s.rows > 8192 || s.cols > 8192)
                fail(at + 16, name + ": implausible size " + std::to_string(s.cols) + "x" + std::to_string(s.rows));
            if (s.optionalHeaderBytes > (1u << 20) || s.commentBytes > (1u << 16))
                fail(at + 24, name + ": implausible optional header or comment size");
            if (s.compression != 0)
                fail(at + 32, name + ": compression scheme " + std::to_string(s.compression) +
                                  " (ADI's writers store streams uncompressed, scheme 0; no other is defined)");
            s.offsetInFrame = frameBytes;
            frameBytes += s.recordBytes();
            list << (i ? "; " : "") << s.describe();
            streams_.push_back(s);
        }
        frameBytes_ = frameBytes;
        if (optBytes > (1u << 20) || commentBytes > (1u << 20))
            fail(24, "an optional file header of " + std::to_string(optBytes) + " bytes and a comment of " +
                         std::to_string(commentBytes) + " bytes (at most 1 MiB each)");
        if (infosEnd + optBytes + commentBytes > size)
            fail(24, "the optional file header (" + std::to_string(optBytes) + " bytes) and comment (" +
                         std::to_string(commentBytes) + " bytes) do not fit in the file");
        const std::uint64_t dataStart = infosEnd + optBytes + commentBytes;
        info_.header["version"] = std::to_string(major) + "." + std::to_string(minor);
        info_.header["streams"] = list.str();
        info_.header["optional_file_header"] = std::string(reinterpret_cast<const char*>(b + infosEnd), optBytes);
        info_.header["file_comment"] = std::string(reinterpret_cast<const char*>(b + infosEnd + optBytes), commentBytes);
        info_.header["frames_in_header"] = std::to_string(nFrames);
        info_.header["frame_bytes"] = std::to_string(frameBytes_);

        depth_ = pickDepthStream(streams_);
        if (depth_ < 0)
            throwInputError(path, "holds no depth stream (streams: " + list.str() +
                                      "): tofmpi needs depth (RADIAL or DEPTH). The viewer writes it to <name>_XYZ.fsf; "
                                      "<name>_RAW.fsf and data_collect's FSF files hold raw phase captures only");
        const FsfStream& d = streams_[std::size_t(depth_)];
        if (d.channel != std::uint32_t(FsfChannel::U16) && d.channel != std::uint32_t(FsfChannel::S16))
            fail(kFsfFileHeaderBytes + kFsfStreamInfoBytes * std::uint64_t(depth_) + 8,
                 "stream " + std::to_string(depth_) + " (" + d.describe() + "): depth in " + fsfChannelName(d.channel) +
                     " has no known unit (ADI writes u16 or s16 millimetres)");
        ab_ = findStream(streams_, FsfStreamType::ActiveBr);
        conf_ = findStream(streams_, FsfStreamType::Conf);
        for (int* other : {&ab_, &conf_})
            if (*other >= 0 && (streams_[std::size_t(*other)].rows != d.rows || streams_[std::size_t(*other)].cols != d.cols)) {
                info_.warnings.push_back(path + ": stream " + std::to_string(*other) + " (" +
                                         streams_[std::size_t(*other)].describe() + ") is not the depth's size; not read");
                *other = -1;
            }
        if (nFrames == 0)
            throwInputError(path, "holds no frames (0 in the header at byte offset 40)");
        indexFrames(tableAt, nFrames, dataStart);
        // The viewer copies only half of a Z stream's bytes (its size is the element count):
        // the stream header says how many it holds.
        const std::uint64_t first = frameOffset(0) + d.offsetInFrame;
        const std::uint32_t stored = loadU32(b + first + 4);
        if (stored < d.dataBytes())
            info_.warnings.push_back(frameContext(path, 0, first) + ": the depth stream (" + d.describe() + ") holds " +
                                     std::to_string(stored) + " of its " + std::to_string(d.dataBytes()) +
                                     " bytes, as the viewer writes its X/Y/Z streams; the rest of each frame is not depth");

        info_.width = int(d.cols);
        info_.height = int(d.rows);
        info_.formatDetail = "FSF " + info_.header["version"] + ", " + std::to_string(nStreams) + " streams, depth from " +
                             fsfStreamTypeName(d.type);
        info_.planes = {"depth"};
        if (ab_ >= 0)
            info_.planes.push_back("ab");
        if (conf_ >= 0)
            info_.planes.push_back("confidence");
        // No calibration in FSF: the user's, a sidecar or a preset. RADIAL is the distance along
        // the ray, DEPTH the Z coordinate.
        resolveCamera(options, std::nullopt,
                      d.type == std::uint32_t(FsfStreamType::Depth) ? DepthKind::Z : DepthKind::Radial);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const std::uint64_t off = frameOffset(index);
        const std::uint8_t* frame = file_.data() + off;
        auto data = [&](int stream) {
            const FsfStream& s = streams_[std::size_t(stream)];
            return frame + s.offsetInFrame + kFsfStreamHeaderBytes + s.optionalHeaderBytes + s.commentBytes;
        };
        const FsfStream& d = streams_[std::size_t(depth_)];
        Frame f;
        f.depth = asFloat(d, data(depth_), true);
        if (ab_ >= 0) {
            asFloat(streams_[std::size_t(ab_)], data(ab_), true).convertTo(f.ab, CV_16U);
        }
        if (conf_ >= 0)
            f.confidence = asFloat(streams_[std::size_t(conf_)], data(conf_), false);
        f.meta.frameNumber = loadU32(frame + d.offsetInFrame); // the stream's TimeStamp: ADI writes the frame index
        f.meta.byteOffset = off;
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    /// Where frame `index` starts: its entry of the table (checked at open), or contiguous
    /// from the end of the header.
    std::uint64_t frameOffset(int index) const
    {
        return tableAt_ ? loadU64(file_.data() + tableAt_ + 8 * std::uint64_t(index))
                        : contiguousStart_ + std::uint64_t(index) * frameBytes_;
    }

    /// Checks the frame offset table at `tableAt`: each entry must hold a whole frame; a bad
    /// entry after good ones opens the frames before it. A table cut by the end of the file
    /// falls back to contiguous frames (as the writer stores them).
    void indexFrames(std::uint64_t tableAt, std::uint32_t nFrames, std::uint64_t dataStart)
    {
        const std::uint64_t size = file_.size();
        const std::string& path = info_.path;
        if (nFrames > (1u << 30))
            throwInputError(path, "byte offset 40: " + std::to_string(nFrames) + " frames (at most 2^30)");
        std::uint64_t frames = 0;
        if (tableAt >= dataStart && tableAt <= size && (size - tableAt) / 8 >= nFrames) {
            for (std::uint32_t k = 0; k < nFrames; ++k, ++frames) {
                const std::uint64_t o = loadU64(file_.data() + tableAt + 8 * std::uint64_t(k));
                if (o < dataStart || o > size || size - o < frameBytes_) {
                    const std::string problem =
                        "the frame table (byte offset " + std::to_string(tableAt + 8 * std::uint64_t(k)) + ") puts it at " +
                        std::to_string(o) + ", where no whole frame of " + std::to_string(frameBytes_) +
                        " bytes fits between the header (" + std::to_string(dataStart) + ") and the end of the file";
                    if (k == 0)
                        throwInputError(frameContext(path, 0, o), problem);
                    info_.warnings.push_back(frameContext(path, int(k), o) + ": " + problem + "; opened the " +
                                             std::to_string(k) + " frames before it");
                    break;
                }
            }
            tableAt_ = tableAt;
            info_.header["frame_table"] = "at byte offset " + std::to_string(tableAt);
        } else {
            const std::uint64_t whole = size > dataStart ? (size - dataStart) / frameBytes_ : 0;
            frames = std::min<std::uint64_t>(whole, nFrames);
            if (frames == 0)
                throwInputError(frameContext(path, 0, dataStart),
                                "truncated: a frame needs " + std::to_string(frameBytes_) + " bytes, " +
                                    std::to_string(size > dataStart ? size - dataStart : 0) + " are left");
            contiguousStart_ = dataStart;
            info_.warnings.push_back(path + ": the frame offset table (byte offset " + std::to_string(tableAt) + ", " +
                                     std::to_string(nFrames) + " entries) is not in the file: read " +
                                     std::to_string(frames) + " contiguous frames, as ADI's writer stores them");
            info_.header["frame_table"] = "missing; frames contiguous";
        }
        info_.frames = int(frames);
    }

    MappedFile file_;
    std::vector<FsfStream> streams_;
    std::uint64_t tableAt_ = 0, contiguousStart_ = 0; ///< the frame offsets' source (see frameOffset)
    std::uint64_t frameBytes_ = 0;
    int depth_ = -1, ab_ = -1, conf_ = -1;
};

} // namespace

bool probeFsf(const std::uint8_t* data, std::uint64_t size)
{
    return data && size >= kFsfFileHeaderBytes && loadU32(data + 4) == kFsfMagic;
}

std::unique_ptr<Recording> openFsf(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<FsfRecording>(path, options);
}

} // namespace detail

FsfFileSpec fsfViewerXyzSpec(int rows, int cols)
{
    FsfFileSpec s;
    s.streams = {{FsfStreamType::ActiveBr, FsfChannel::U16, rows, cols, "ADI", "IR"},
                 {FsfStreamType::Radial, FsfChannel::S16, rows, cols, "", "DEPTH"},
                 {FsfStreamType::X, FsfChannel::S16, rows, cols, "", "X"},
                 {FsfStreamType::Y, FsfChannel::S16, rows, cols, "", "Y"},
                 {FsfStreamType::Depth, FsfChannel::S16, rows, cols, "", "Z"}};
    return s;
}

void writeFsf(const std::string& path, const FsfFileSpec& spec, const std::vector<FsfFrame>& frames)
{
    QByteArray b;
    auto put = [&b](const void* p, std::size_t n) { b.append(static_cast<const char*>(p), qsizetype(n)); };
    auto u32 = [&put](std::uint32_t v) { put(&v, 4); };
    const std::uint32_t n = std::uint32_t(spec.streams.size());
    std::uint64_t frameBytes = 0;
    for (const FsfStreamSpec& s : spec.streams)
        frameBytes += kFsfStreamHeaderBytes + s.optionalHeader.size() + s.comment.size() +
                      std::uint64_t(fsfChannelBytes(std::uint32_t(s.channel))) * s.rows * s.cols;
    const std::uint64_t dataStart =
        kFsfFileHeaderBytes + kFsfStreamInfoBytes * n + spec.optionalHeader.size() + spec.comment.size();
    const std::uint64_t tableAt = dataStart + frameBytes * frames.size();
    u32(std::uint32_t(kFsfFileHeaderBytes + kFsfStreamInfoBytes * n));
    u32(kFsfMagic);
    put(&spec.major, 2);
    put(&spec.minor, 2);
    for (std::uint32_t v : {std::uint32_t(kFsfFileHeaderBytes), std::uint32_t(kFsfStreamInfoBytes),
                            std::uint32_t(kFsfStreamHeaderBytes), std::uint32_t(spec.optionalHeader.size()),
                            std::uint32_t(spec.comment.size())})
        u32(v);
    put(&tableAt, 8);
    u32(std::uint32_t(frames.size()));
    u32(n);
    for (const FsfStreamSpec& s : spec.streams)
        for (std::uint32_t v : {0u, std::uint32_t(s.type), std::uint32_t(s.channel), fsfChannelBytes(std::uint32_t(s.channel)),
                                std::uint32_t(s.rows), std::uint32_t(s.cols), std::uint32_t(s.optionalHeader.size()),
                                std::uint32_t(s.comment.size()), 0u})
            u32(v);
    b.append(spec.optionalHeader.data(), qsizetype(spec.optionalHeader.size()));
    b.append(spec.comment.data(), qsizetype(spec.comment.size()));
    for (const FsfFrame& f : frames) {
        if (f.planes.size() != spec.streams.size())
            throwUsageError("FSF writer: a frame needs one plane per stream");
        for (std::size_t i = 0; i < spec.streams.size(); ++i) {
            const FsfStreamSpec& s = spec.streams[i];
            const cv::Mat& m = f.planes[i];
            const std::uint32_t bpp = fsfChannelBytes(std::uint32_t(s.channel));
            if (m.rows != s.rows || m.cols != s.cols || m.channels() != 1 || m.elemSize1() != bpp)
                throwUsageError("FSF writer: stream " + std::to_string(i) + " needs " + std::to_string(s.cols) + "x" +
                                std::to_string(s.rows) + " planes of " + fsfChannelName(std::uint32_t(s.channel)));
            u32(f.timestamp);
            u32(std::uint32_t(std::uint64_t(bpp) * s.rows * s.cols));
            b.append(s.optionalHeader.data(), qsizetype(s.optionalHeader.size()));
            b.append(s.comment.data(), qsizetype(s.comment.size()));
            const cv::Mat c = m.isContinuous() ? m : m.clone();
            put(c.data, std::size_t(bpp) * s.rows * s.cols);
        }
    }
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const std::uint64_t o = dataStart + k * frameBytes;
        put(&o, 8);
    }
    writeFileAtomically(path, b);
}

} // namespace tofmpi
