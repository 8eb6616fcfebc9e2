// ADI ROS `.bin` files: the frame records are fixed-size from the first-frame position, so the
// index is arithmetic and nothing but the header and camera-info block is read at open time.

#include "io/ros_bin.h"

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"

#include <QByteArray>

#include <cmath>
#include <cstring>
#include <sstream>

namespace tofmpi {

namespace {

constexpr std::uint32_t kMaxD = 64;

/// The header and camera-info block, or what is wrong with them ("" when fine).
std::string parseHeader(const std::uint8_t* b, std::uint64_t size, RosBinHeader& h)
{
    if (size < kRosBinHeaderBytes + 72 + 4)
        return "file of " + std::to_string(size) + " bytes is shorter than a ROS .bin header and camera info";
    h.totalFrames = loadU32(b + 0);
    h.width = loadU32(b + 4);
    h.height = loadU32(b + 8);
    h.bytesPerPixel = loadU32(b + 12);
    h.version = loadU32(b + 16);
    h.firstFramePosition = loadU32(b + 20);
    h.framePitch = loadU32(b + 24);
    h.deviceTimestampNs = loadU64(b + 28);
    std::ostringstream os;
    if (h.version < 1 || h.version > 4)
        os << "version " << h.version << " at byte offset 16 (known: 1 to 4)";
    else if (h.bytesPerPixel != 2)
        os << "bytes per pixel " << h.bytesPerPixel << " at byte offset 12 (expected 2)";
    else if (h.width == 0 || h.height == 0 || h.width > 8192 || h.height > 8192)
        os << "implausible image size " << h.width << "x" << h.height << " at byte offset 4";
    if (!os.str().empty())
        return os.str();
    for (int i = 0; i < 9; ++i)
        h.K[std::size_t(i)] = loadF64(b + 36 + 8 * i);
    const std::uint32_t nD = loadU32(b + 108);
    if (nD > kMaxD)
        return "camera info lists " + std::to_string(nD) + " distortion coefficients at byte offset 108";
    const std::uint64_t end = 112 + 8 * std::uint64_t(nD) + 72 + 96; // = 280 + 8 nD
    if (size < end)
        return "the camera info block needs " + std::to_string(end) + " bytes, the file has " + std::to_string(size);
    h.D.resize(nD);
    for (std::uint32_t i = 0; i < nD; ++i)
        h.D[i] = loadF64(b + 112 + 8 * i);
    const std::uint8_t* r = b + 112 + 8 * nD;
    for (int i = 0; i < 9; ++i)
        h.R[std::size_t(i)] = loadF64(r + 8 * i);
    for (int i = 0; i < 12; ++i)
        h.P[std::size_t(i)] = loadF64(r + 72 + 8 * i);
    if (h.firstFramePosition != end) {
        std::ostringstream e;
        e << "first-frame position " << h.firstFramePosition << " at byte offset 20 does not follow the camera info ("
          << end << " with " << nD << " distortion coefficients)";
        return e.str();
    }
    return {};
}

} // namespace

std::uint64_t RosBinHeader::frameBytes() const
{
    const std::uint64_t plane = std::uint64_t(width) * height * bytesPerPixel;
    std::uint64_t n = 2 * (8 + plane);
    if (version >= 3)
        n += 8 + plane;
    if (version >= 4)
        n += 3 * plane;
    return n;
}

namespace detail {

namespace {

class RosBinRecording final : public Recording {
public:
    RosBinRecording(const std::string& path, const OpenOptions& options) : file_(path)
    {
        info_.path = path;
        info_.format = Format::RosBin;
        info_.bytes = file_.size();
        const std::string problem = parseHeader(file_.data(), file_.size(), h_);
        if (!problem.empty())
            throwInputError(path, problem);
        frameBytes_ = h_.frameBytes();
        const std::uint64_t body = file_.size() - h_.firstFramePosition;
        info_.frames = int(std::min<std::uint64_t>(body / frameBytes_, 1u << 30));
        if (info_.frames == 0)
            throwInputError(path, "truncated: frame 0 at byte offset " + std::to_string(h_.firstFramePosition) +
                                      " needs " + std::to_string(frameBytes_) + " bytes, the file has " +
                                      std::to_string(body) + " after the header");
        if (body % frameBytes_)
            info_.warnings.push_back(frameContext(path, info_.frames, offsetOf(info_.frames)) + ": " +
                                     std::to_string(body % frameBytes_) + " trailing bytes are not a whole frame (" +
                                     std::to_string(frameBytes_) + " bytes); ignored");
        if (h_.totalFrames != std::uint32_t(info_.frames))
            info_.warnings.push_back(path + ": the header says " + std::to_string(h_.totalFrames) +
                                     " frames, the file holds " + std::to_string(info_.frames));
        info_.width = int(h_.width);
        info_.height = int(h_.height);
        info_.formatDetail = "ADI ROS .bin, version " + std::to_string(h_.version);
        info_.planes = {"depth", "ab"};
        if (h_.version >= 3)
            info_.planes.push_back("confidence");
        if (h_.version >= 4)
            info_.planes.push_back("xyz");
        info_.header["version"] = std::to_string(h_.version);
        info_.header["frames_in_header"] = std::to_string(h_.totalFrames);
        info_.header["frame_bytes"] = std::to_string(frameBytes_);
        info_.header["first_frame_position"] = std::to_string(h_.firstFramePosition);
        info_.header["distortion_coefficients"] = std::to_string(h_.D.size());
        info_.header["device_timestamp_ns"] = std::to_string(h_.deviceTimestampNs);
        CameraModel cam;
        cam.width = info_.width;
        cam.height = info_.height;
        cam.K = {h_.K[0], h_.K[4], h_.K[2], h_.K[5]};
        // D by its length: 16 (version 1: eight zeros, then the rational eight), 8 rational, 5
        // plumb_bob; the k1 k2 p1 p2 k3 k4 k5 k6 order of ROS and OpenCV.
        const std::size_t first = h_.D.size() == 16 ? 8 : 0;
        const std::size_t n = std::min<std::size_t>(8, h_.D.size() - first);
        for (std::size_t i = 0; i < n; ++i)
            cam.distortion.coeffs[i] = h_.D[first + i];
        cam.distortion.model = n >= 8 ? DistortionModel::Rational : n >= 5 ? DistortionModel::BrownConrady
                                                                           : DistortionModel::None;
        if (h_.D.size() != 0 && h_.D.size() != 5 && h_.D.size() != 8 && h_.D.size() != 16)
            info_.warnings.push_back(path + ": " + std::to_string(h_.D.size()) +
                                     " distortion coefficients (5, 8 or 16 expected); the first " + std::to_string(n) +
                                     " are used");
        if (cam.distortion.isZero())
            cam.distortion.model = DistortionModel::None;
        cam.sourceDetail = "the ROS .bin camera info (K, " + std::to_string(h_.D.size()) + " D)";
        std::optional<CameraModel> headerCamera;
        if (cam.K.valid())
            headerCamera = cam;
        else
            info_.warnings.push_back(path + ": the camera info holds no usable K; using a preset");
        // The ADTF31xx driver publishes radial depth (the ToF SDK's output).
        resolveCamera(options, headerCamera, DepthKind::Radial);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const std::uint64_t off = offsetOf(index);
        const std::uint8_t* p = file_.data() + off;
        const std::size_t px = std::size_t(h_.width) * h_.height, plane = px * 2;
        Frame f;
        const std::int64_t tDepth = loadI64(p), tAb = loadI64(p + 8 + plane);
        cv::Mat raw(int(h_.height), int(h_.width), CV_16UC1);
        std::memcpy(raw.data, p + 8, plane);
        raw.convertTo(f.depth, CV_32F);
        f.ab.create(int(h_.height), int(h_.width), CV_16UC1);
        std::memcpy(f.ab.data, p + 16 + plane, plane);
        std::size_t at = 16 + 2 * plane;
        if (h_.version >= 3) {
            cv::Mat c(int(h_.height), int(h_.width), CV_16UC1);
            std::memcpy(c.data, p + at + 8, plane);
            c.convertTo(f.confidence, CV_32F);
            at += 8 + plane;
        }
        if (h_.version >= 4) {
            f.xyz.create(int(h_.height), int(h_.width), CV_16SC3);
            std::memcpy(f.xyz.data, p + at, 3 * plane);
        }
        if (tDepth != tAb) // read_rosbags keeps only pairs with one stamp: a damaged record
            throwInputError(frameContext(info_.path, index, off),
                            "the depth and AB timestamps differ (" + std::to_string(tDepth) + " and " +
                                std::to_string(tAb) + " ns): the frame record is damaged or misaligned");
        f.meta.timestampS = double(tDepth) * 1e-9;
        f.meta.frameNumber = std::uint32_t(index);
        f.meta.byteOffset = off;
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    std::uint64_t offsetOf(int index) const { return h_.firstFramePosition + std::uint64_t(index) * frameBytes_; }

    MappedFile file_;
    RosBinHeader h_;
    std::uint64_t frameBytes_ = 0;
};

} // namespace

bool probeRosBin(const std::uint8_t* data, std::uint64_t size)
{
    RosBinHeader h;
    return data && parseHeader(data, size, h).empty();
}

std::unique_ptr<Recording> openRosBin(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<RosBinRecording>(path, options);
}

} // namespace detail

std::vector<std::uint8_t> rosBinHeaderBytes(RosBinHeader h)
{
    h.bytesPerPixel = 2;
    h.firstFramePosition = std::uint32_t(280 + 8 * h.D.size());
    std::vector<std::uint8_t> b;
    auto put = [&b](const void* p, std::size_t n) {
        b.insert(b.end(), static_cast<const std::uint8_t*>(p), static_cast<const std::uint8_t*>(p) + n);
    };
    for (std::uint32_t v : {h.totalFrames, h.width, h.height, h.bytesPerPixel, h.version, h.firstFramePosition,
                            h.framePitch})
        put(&v, 4);
    put(&h.deviceTimestampNs, 8);
    put(h.K.data(), 72);
    const std::uint32_t nD = std::uint32_t(h.D.size());
    put(&nD, 4);
    put(h.D.data(), 8 * h.D.size());
    put(h.R.data(), 72);
    put(h.P.data(), 96);
    return b;
}

void writeRosBin(const std::string& path, RosBinHeader h, const std::vector<RosBinFrame>& frames)
{
    const std::size_t px = std::size_t(h.width) * h.height, plane = px * 2;
    h.totalFrames = std::uint32_t(frames.size());
    if (!frames.empty())
        h.deviceTimestampNs = std::uint64_t(frames[0].stampNs);
    const std::vector<std::uint8_t> header = rosBinHeaderBytes(h);
    QByteArray b(reinterpret_cast<const char*>(header.data()), qsizetype(header.size()));
    auto put = [&b](const void* p, std::size_t n) { b.append(static_cast<const char*>(p), qsizetype(n)); };
    const QByteArray zeros(qsizetype(3 * plane), '\0');
    for (const RosBinFrame& f : frames) {
        auto plane16 = [&](const cv::Mat& m, int channels) {
            if (m.empty()) {
                b.append(zeros.constData(), qsizetype(plane * std::size_t(channels)));
                return;
            }
            if (m.cols != int(h.width) || m.rows != int(h.height) || m.channels() != channels || m.elemSize1() != 2)
                throwUsageError("ROS .bin writer: planes must be " + std::to_string(h.width) + "x" +
                                std::to_string(h.height) + " 16-bit");
            const cv::Mat c = m.isContinuous() ? m : m.clone();
            put(c.data, plane * std::size_t(channels));
        };
        put(&f.stampNs, 8);
        plane16(f.depth, 1);
        put(&f.stampNs, 8);
        plane16(f.ab, 1);
        if (h.version >= 3) {
            put(&f.stampNs, 8);
            plane16(f.confidence, 1);
        }
        if (h.version >= 4)
            plane16(f.xyz, 3);
    }
    writeFileAtomically(path, b);
}

} // namespace tofmpi
