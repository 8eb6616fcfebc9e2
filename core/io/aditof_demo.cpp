// aditof-demo recordings of aditof_sdk v1-v3 (AD-96TOF1-EBZ and friends). Fields are written one
// at a time, little-endian, without padding; there is no magic beyond the version byte.
//   A0  v1.0-v1.6 : 12 B {u32 height(=960), u32 width, u32 fps}; frame = 640x960 u16 block,
//                   depth 640x480 first, then IR 640x480
//   A0' v2.0.0    : 12 B {u32 height(=480), u32 width, u32 fps}; frame = depth only
//   A1a v2.0.1    : 77 B header (no RGB fields); frame = depth only
//   A1b v3.x      : 86 B header; frame = depth, IR, then RGB (rgbW x rgbH u16) if rgbEnabled
// and the ToF viewer's (ADIToFGUI v2.1-v4.3, ADSD3100/3030/ADTF3175) `.raw`:
//   B1            : 12 B {u32 height, u32 width, u32 N (the requested frame count, 1-300)};
//                   frame = AB W x H u16 first, then depth W x H u16

#include "common/error.h"
#include "io/readers.h"

#include <opencv2/core.hpp>

#include <cstring>

namespace tofmpi::detail {

namespace {

struct DemoLayout {
    Format variant = Format::Auto;
    std::uint64_t headerBytes = 0;
    int width = 0, height = 0;        ///< of the depth image
    bool hasIr = false;
    bool abFirst = false;             ///< the viewer's .raw: AB, then depth
    int rgbWidth = 0, rgbHeight = 0;  ///< 0 unless rgbEnabled
    std::uint64_t frameBytes() const
    {
        const std::uint64_t px = std::uint64_t(width) * height;
        return px * 2 * (hasIr ? 2 : 1) + std::uint64_t(rgbWidth) * rgbHeight * 2;
    }
};

bool plausibleSize(std::uint32_t w, std::uint32_t h)
{
    return w >= 16 && h >= 16 && w <= 4096 && h <= 4096;
}

/// Field offsets of the A1 header after the size fields; A1a lacks the 9 bytes of RGB fields.
struct A1Fields {
    std::uint64_t fps, gain, offset, bitCount, minDepth, maxDepth, pixelHeight, pixelWidth, fx;
};
constexpr A1Fields kA1b{18, 22, 26, 30, 34, 38, 42, 46, 50};
constexpr A1Fields kA1a{9, 13, 17, 21, 25, 29, 33, 37, 41};

DemoLayout layoutFor(Format variant, const std::uint8_t* d, std::uint64_t size)
{
    DemoLayout L;
    L.variant = variant;
    if (variant == Format::AditofA0 || variant == Format::AditofA0Depth) {
        if (size < 12)
            return {};
        const std::uint32_t h = loadU32(d), w = loadU32(d + 4);
        L.headerBytes = 12;
        L.width = int(w);
        L.height = variant == Format::AditofA0 ? int(h / 2) : int(h);
        L.hasIr = variant == Format::AditofA0;
        return L;
    }
    if (variant == Format::ViewerRaw) {
        if (size < 12)
            return {};
        L.headerBytes = 12;
        L.height = int(std::min<std::uint32_t>(loadU32(d), 1u << 20));
        L.width = int(std::min<std::uint32_t>(loadU32(d + 4), 1u << 20));
        L.hasIr = L.abFirst = true;
        return L;
    }
    const std::uint64_t need = variant == Format::AditofA1b ? 86 : 77;
    if (size < need || d[0] != 1)
        return {};
    L.headerBytes = need;
    L.height = int(loadU32(d + 1));
    L.width = int(loadU32(d + 5));
    if (variant == Format::AditofA1b) {
        L.hasIr = true;
        if (d[17] == 1) {
            L.rgbHeight = int(loadU32(d + 9));
            L.rgbWidth = int(loadU32(d + 13));
        }
    }
    return L;
}

bool a1bFieldsPlausible(const std::uint8_t* d)
{
    const std::uint32_t rh = loadU32(d + 9), rw = loadU32(d + 13);
    return (rh == 0 || rh == 1080) && (rw == 0 || rw == 1920) && d[17] <= 1;
}

class AditofDemoRecording final : public Recording {
public:
    AditofDemoRecording(const std::string& path, const OpenOptions& options, Format variant)
        : file_(path)
    {
        info_.path = path;
        info_.format = variant;
        info_.bytes = file_.size();
        layout_ = layoutFor(variant, file_.data(), file_.size());
        if (layout_.variant == Format::Auto || !plausibleSize(layout_.width, layout_.height))
            throwInputError(path, std::string(variant == Format::ViewerRaw ? "not a ToF viewer .raw recording"
                                                                           : "not an aditof-demo recording of variant " +
                                                                                 formatName(variant)) +
                                      " (header missing, or an implausible size " + std::to_string(layout_.width) +
                                      "x" + std::to_string(layout_.height) + " in its first bytes)");
        if (layout_.rgbWidth > 4096 || layout_.rgbHeight > 4096)
            throwInputError(path, "implausible RGB size in the header");
        const std::uint64_t payload = file_.size() - layout_.headerBytes;
        const std::uint64_t fb = layout_.frameBytes();
        info_.frames = int(payload / fb);
        if (info_.frames == 0)
            throw Error(ErrorCode::InvalidInput,
                        frameContext(path, 0, layout_.headerBytes) + ": truncated: the frame needs " +
                            std::to_string(fb) + " bytes, " + std::to_string(payload) + " are left");
        if (payload % fb != 0)
            info_.warnings.push_back(
                frameContext(path, info_.frames, layout_.headerBytes + info_.frames * fb) +
                ": truncated: " + std::to_string(payload % fb) + " bytes of a frame of " +
                std::to_string(fb) + "; opened the " + std::to_string(info_.frames) +
                " whole frames before it");
        info_.width = layout_.width;
        info_.height = layout_.height;
        info_.planes = {"depth"};
        if (layout_.hasIr)
            info_.planes.push_back("ir");
        if (layout_.rgbWidth > 0)
            info_.planes.push_back("rgb");
        std::optional<CameraModel> headerCam;
        const std::uint8_t* d = file_.data();
        DepthKind kind = DepthKind::Z;
        if (variant == Format::ViewerRaw) {
            info_.formatDetail = "ToF viewer .raw (12-byte header, AB then depth)";
            info_.header["requested_frames"] = std::to_string(loadU32(d + 8));
            info_.planes = {"depth", "ab"};
            if (loadU32(d + 8) != std::uint32_t(info_.frames))
                info_.warnings.push_back(path + ": " + std::to_string(loadU32(d + 8)) + " frames were requested, " +
                                         std::to_string(info_.frames) + " were recorded");
            // The ToF SDK's depth on these sensors is the distance along the ray; no intrinsics
            // in the file.
            kind = DepthKind::Radial;
        } else if (variant == Format::AditofA0 || variant == Format::AditofA0Depth) {
            info_.formatDetail = variant == Format::AditofA0
                                     ? "aditof-demo v1.x (12-byte header, depth + IR)"
                                     : "aditof-demo v2.0.0 (12-byte header, depth only)";
            info_.header["fps"] = std::to_string(loadU32(d + 8));
        } else {
            const A1Fields& F = variant == Format::AditofA1b ? kA1b : kA1a;
            info_.formatDetail = variant == Format::AditofA1b
                                     ? "aditof-demo v3.x (86-byte header)"
                                     : "aditof-demo v2.0.1 (77-byte header, depth only)";
            info_.header["version"] = std::to_string(d[0]);
            info_.header["fps"] = std::to_string(loadU32(d + F.fps));
            info_.header["depth_gain"] = std::to_string(loadF32(d + F.gain));
            info_.header["depth_offset"] = std::to_string(loadF32(d + F.offset));
            info_.header["bit_count"] = std::to_string(loadI32(d + F.bitCount));
            info_.header["min_depth_mm"] = std::to_string(loadI32(d + F.minDepth));
            info_.header["max_depth_mm"] = std::to_string(loadI32(d + F.maxDepth));
            info_.header["pixel_width_mm"] = std::to_string(loadF32(d + F.pixelWidth));
            info_.header["pixel_height_mm"] = std::to_string(loadF32(d + F.pixelHeight));
            if (variant == Format::AditofA1b)
                info_.header["rgb_enabled"] = std::to_string(d[17]);
            CameraModel c;
            c.width = layout_.width;
            c.height = layout_.height;
            c.K = {loadF32(d + F.fx), loadF32(d + F.fx + 4), loadF32(d + F.fx + 8),
                   loadF32(d + F.fx + 12)};
            c.distortion.model = DistortionModel::BrownConrady;
            // Header order k1 k2 p1 p2 k3 equals OpenCV's order.
            for (int i = 0; i < 5; ++i)
                c.distortion.coeffs[std::size_t(i)] = loadF32(d + F.fx + 16 + 4 * std::uint64_t(i));
            // Depth is Z and, from SDK v3.1, already undistorted: pinhole back-projection.
            c.undistort = false;
            c.depthKind = DepthKind::Z;
            c.sourceDetail = "aditof-demo header";
            if (c.K.valid())
                headerCam = c;
        }
        resolveCamera(options, headerCam, kind);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const std::uint64_t off = layout_.headerBytes + std::uint64_t(index) * layout_.frameBytes();
        const std::uint8_t* p = file_.data() + off;
        const int w = layout_.width, h = layout_.height;
        const std::size_t px = std::size_t(w) * h;
        Frame f;
        const std::uint8_t* depth = layout_.abFirst ? p + px * 2 : p;
        cv::Mat raw(h, w, CV_16UC1);
        std::memcpy(raw.data, depth, px * 2);
        raw.convertTo(f.depth, CV_32F);
        if (layout_.hasIr) {
            f.ab.create(h, w, CV_16UC1);
            std::memcpy(f.ab.data, layout_.abFirst ? p : p + px * 2, px * 2);
        }
        f.meta.byteOffset = off;
        f.meta.frameNumber = std::uint32_t(index);
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    MappedFile file_;
    DemoLayout layout_;
};

} // namespace

Format probeAditofDemo(const std::uint8_t* d, std::uint64_t size)
{
    auto divides = [&](Format v) {
        const DemoLayout L = layoutFor(v, d, size);
        return L.variant != Format::Auto && plausibleSize(L.width, L.height) &&
               size > L.headerBytes && (size - L.headerBytes) % L.frameBytes() == 0;
    };
    // A1: version byte 1 followed by height and width.
    if (size >= 77 && d[0] == 1 && plausibleSize(loadU32(d + 5), loadU32(d + 1))) {
        const bool b = size >= 86 && a1bFieldsPlausible(d);
        if (b && divides(Format::AditofA1b))
            return Format::AditofA1b;
        if (divides(Format::AditofA1a))
            return Format::AditofA1a;
        if (b)
            return Format::AditofA1b; // truncated tail; the reader warns
        if (loadU32(d + 1) == 480 && loadU32(d + 5) == 640)
            return Format::AditofA1a;
    }
    // A0: 12-byte header {height, width, fps}, 640x960 (depth + IR) or 640x480 (depth only).
    if (size >= 12) {
        const std::uint32_t h = loadU32(d), w = loadU32(d + 4), fps = loadU32(d + 8);
        if (w == 640 && fps <= 1000) {
            if (h == 960 && divides(Format::AditofA0))
                return Format::AditofA0;
            if (h == 480 && divides(Format::AditofA0Depth))
                return Format::AditofA0Depth;
        }
    }
    return Format::Auto;
}

bool probeViewerRaw(const std::uint8_t* d, std::uint64_t size)
{
    const DemoLayout L = layoutFor(Format::ViewerRaw, d, size);
    if (L.variant == Format::Auto || !plausibleSize(std::uint32_t(L.width), std::uint32_t(L.height)) ||
        size < L.headerBytes + L.frameBytes())
        return false;
    const std::uint64_t frames = (size - L.headerBytes) / L.frameBytes();
    const std::uint32_t requested = loadU32(d + 8);
    if (frames == requested && (size - L.headerBytes) % L.frameBytes() == 0)
        return true; // every requested frame, nothing else
    // Stopped early or cut: only at the sizes of the viewer's sensors (ADSD3100, ADSD3030,
    // ADTF3175 modes), not 640x480 or 640x360, which aditof-demo and Pico files have.
    static const int viewerSizes[][2] = {{1024, 1024}, {512, 512}, {512, 640}, {640, 512}, {256, 320}, {320, 256}};
    for (const auto& wh : viewerSizes)
        if (wh[0] == L.width && wh[1] == L.height)
            return requested >= frames && requested <= 100000;
    return false;
}

std::unique_ptr<Recording> openAditofDemo(const std::string& path, const OpenOptions& options,
                                          Format variant)
{
    return std::make_unique<AditofDemoRecording>(path, options, variant);
}

} // namespace tofmpi::detail
