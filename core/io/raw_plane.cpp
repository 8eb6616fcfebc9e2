// Headerless planes (ToF SDK v2.1-v4.3 data_collect, http-server dumps): W x H pixels per frame,
// frames concatenated, no metadata. Width, height and type come from the user, or for depth
// from a well-known sensor size when the file holds exactly one plane.

#include "common/error.h"
#include "io/readers.h"

#include <opencv2/core.hpp>

#include <cstring>

namespace tofmpi::detail {

namespace {

std::size_t bytesPerPixel(RawPlaneType t)
{
    switch (t) {
    case RawPlaneType::Depth:
    case RawPlaneType::Ab: return 2;
    case RawPlaneType::Confidence: return 4;
    case RawPlaneType::Xyz: return 6;
    }
    return 2;
}

const char* typeName(RawPlaneType t)
{
    switch (t) {
    case RawPlaneType::Depth: return "depth";
    case RawPlaneType::Ab: return "ab";
    case RawPlaneType::Confidence: return "confidence";
    case RawPlaneType::Xyz: return "xyz";
    }
    return "depth";
}

class RawPlaneRecording final : public Recording {
public:
    RawPlaneRecording(const std::string& path, const OpenOptions& options)
        : file_(path), type_(options.rawType)
    {
        info_.path = path;
        info_.format = Format::RawPlane;
        info_.bytes = file_.size();
        int w = options.width, h = options.height;
        if (w <= 0 || h <= 0) {
            if (type_ != RawPlaneType::Depth || !probeRawPlane(file_.size(), w, h))
                throwInputError(path, "headerless plane of " + std::to_string(file_.size()) +
                                          " bytes: give --width and --height");
            info_.warnings.push_back("headerless file: assumed one " + std::to_string(w) + "x" +
                                     std::to_string(h) + " depth plane from its size");
        }
        if (w > 16384 || h > 16384)
            throwUsageError("plane size " + std::to_string(w) + "x" + std::to_string(h) +
                            " is implausible");
        width_ = w;
        height_ = h;
        const std::uint64_t fb = std::uint64_t(w) * h * bytesPerPixel(type_);
        info_.frames = int(file_.size() / fb);
        if (info_.frames == 0)
            throwInputError(path, "file has " + std::to_string(file_.size()) + " bytes, one " +
                                      std::to_string(w) + "x" + std::to_string(h) + " " +
                                      typeName(type_) + " plane needs " + std::to_string(fb));
        if (file_.size() % fb != 0)
            info_.warnings.push_back(
                frameContext(path, info_.frames, std::uint64_t(info_.frames) * fb) + ": " +
                std::to_string(file_.size() % fb) + " trailing bytes are not a whole plane (" +
                std::to_string(fb) + " bytes); ignored");
        info_.width = w;
        info_.height = h;
        info_.formatDetail = std::string("headerless ") + typeName(type_) + " planes";
        info_.planes = {typeName(type_)};
        if (type_ == RawPlaneType::Xyz)
            info_.planes.push_back("depth");
        // Raw ADSD3500 dumps carry radial depth; XYZ-derived depth is Z.
        resolveCamera(options, std::nullopt,
                      type_ == RawPlaneType::Xyz ? DepthKind::Z : DepthKind::Radial);
        if (type_ == RawPlaneType::Xyz)
            refineCameraFromFrame(readFrameImpl(0), options);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const std::size_t px = std::size_t(width_) * height_;
        const std::uint64_t off = std::uint64_t(index) * px * bytesPerPixel(type_);
        const std::uint8_t* p = file_.data() + off;
        Frame f;
        f.depth = cv::Mat::zeros(height_, width_, CV_32FC1);
        switch (type_) {
        case RawPlaneType::Depth: {
            cv::Mat raw(height_, width_, CV_16UC1);
            std::memcpy(raw.data, p, px * 2);
            raw.convertTo(f.depth, CV_32F);
            break;
        }
        case RawPlaneType::Ab:
            f.ab.create(height_, width_, CV_16UC1);
            std::memcpy(f.ab.data, p, px * 2);
            break;
        case RawPlaneType::Confidence:
            f.confidence.create(height_, width_, CV_32FC1);
            std::memcpy(f.confidence.data, p, px * 4);
            break;
        case RawPlaneType::Xyz:
            f.xyz.create(height_, width_, CV_16SC3);
            std::memcpy(f.xyz.data, p, px * 6);
            for (std::size_t i = 0; i < px; ++i)
                f.depth.at<float>(int(i)) = std::max<float>(0, f.xyz.at<cv::Vec3s>(int(i))[2]);
            break;
        }
        f.meta.byteOffset = off;
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    MappedFile file_;
    RawPlaneType type_;
    int width_ = 0, height_ = 0;
};

} // namespace

const std::vector<std::pair<int, int>>& knownSensorSizes()
{
    static const std::vector<std::pair<int, int>> known = {{1024, 1024}, {512, 512}, {640, 480}, {640, 512},
                                                           {512, 640},   {256, 320}, {320, 256}, {640, 360}};
    return known;
}

bool probeRawPlane(std::uint64_t size, int& width, int& height)
{
    int matches = 0;
    for (const auto& [w, h] : knownSensorSizes())
        if (std::uint64_t(w) * std::uint64_t(h) * 2 == size) {
            width = w;
            height = h;
            ++matches;
        }
    return matches == 1;
}

std::unique_ptr<Recording> openRawPlanes(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<RawPlaneRecording>(path, options);
}

} // namespace tofmpi::detail
