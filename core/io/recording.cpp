#include "io/recording.h"

#include "common/error.h"
#include "geometry/estimate.h"
#include "geometry/presets.h"
#include "geometry/sidecar.h"
#include "io/reader_table.h"
#include "io/readers.h"


#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace tofmpi {

namespace {
/// Horizontal field of view assumed when nothing at all is known about a camera.
constexpr double kGenericFovDeg = 70.0;
} // namespace

std::string formatName(Format f)
{
    for (const ReaderEntry& e : readerTable())
        if (e.format == f)
            return e.name;
    return "auto";
}

Format parseFormat(const std::string& name)
{
    std::string n = name;
    std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
    if (n == "auto" || n == "aditof") // aditof: let detection pick the variant
        return Format::Auto;
    if (n == "bin")
        return Format::AdiBin;
    for (const ReaderEntry& e : readerTable())
        if (n == e.name)
            return e.format;
    throwUsageError("unknown format '" + name + "' (known: " + formatNames() + ")");
}

std::string formatNames()
{
    std::string s = "auto";
    for (const ReaderEntry& e : readerTable())
        s += ", " + std::string(e.name);
    return s;
}

RawPlaneType parseRawPlaneType(const std::string& name)
{
    if (name == "depth")
        return RawPlaneType::Depth;
    if (name == "ab" || name == "ir")
        return RawPlaneType::Ab;
    if (name == "conf" || name == "confidence")
        return RawPlaneType::Confidence;
    if (name == "xyz")
        return RawPlaneType::Xyz;
    throwUsageError("unknown plane type '" + name + "' (expected depth, ab, confidence or xyz)");
}

Frame Recording::readFrame(int index) const
{
    if (index < 0 || index >= info_.frames)
        throwInputError(info_.path, "frame " + std::to_string(index) + " does not exist (" +
                                        std::to_string(info_.frames) + " frames)");
    Frame f = readFrameImpl(index);
    f.index = index;
    if (f.camera.width != f.depth.cols || f.camera.height != f.depth.rows)
        f.camera = cameraFor(f.depth.cols, f.depth.rows);
    return f;
}

void Recording::resolveCamera(const OpenOptions& options,
                              const std::optional<CameraModel>& headerCamera,
                              DepthKind formatDepthKind)
{
    const int w = info_.width, h = info_.height;
    CameraModel cam;
    bool sidecarKind = false;
    if (options.camera) {
        cam = *options.camera;
        cam.source = IntrinsicsSource::User;
        if (cam.sourceDetail.empty())
            cam.sourceDetail = "given by the user";
    } else if (!options.cameraPreset.empty()) {
        cam = cameraPreset(options.cameraPreset).camera;
        cam.sourceDetail += " (chosen by the user)";
    } else if (auto side = readCameraSidecar(info_.path, &sidecarKind)) {
        cam = *side;
    } else if (headerCamera && headerCamera->K.valid()) {
        cam = *headerCamera;
        cam.source = IntrinsicsSource::Header;
    } else if (auto preset = presetForSize(w, h)) {
        cam = preset->camera;
        cam.sourceDetail += " (nominal, from the image size)";
    } else {
        cam.K.fx = cam.K.fy = (w / 2.0) / std::tan(kGenericFovDeg * M_PI / 360.0);
        cam.K.cx = (w - 1) / 2.0;
        cam.K.cy = (h - 1) / 2.0;
        cam.source = IntrinsicsSource::Preset;
        cam.sourceDetail = "generic 70 deg field of view (no intrinsics known)";
        info_.warnings.push_back("no intrinsics known for " + std::to_string(w) + "x" +
                                 std::to_string(h) +
                                 ": assuming a 70 deg field of view; give --intrinsics, "
                                 "--camera-preset or a camera.json sidecar");
    }
    if (cam.width == 0 || cam.height == 0) {
        cam.width = w;
        cam.height = h;
    } else if (cam.width != w || cam.height != h) {
        info_.warnings.push_back("intrinsics are for " + std::to_string(cam.width) + "x" +
                                 std::to_string(cam.height) + ", frames are " +
                                 std::to_string(w) + "x" + std::to_string(h) +
                                 ": intrinsics scaled");
        cam = cam.scaledTo(w, h);
    }
    // Depth kind: explicit option, then a sidecar that states it, then the format's convention
    // (user intrinsics and presets describe the lens, not what the depth plane stores).
    if (options.depthKind)
        cam.depthKind = *options.depthKind;
    else if (!sidecarKind)
        cam.depthKind = formatDepthKind;
    validateCamera(cam, info_.path);
    info_.camera = cam;
}

void Recording::refineCameraFromFrame(const Frame& first, const OpenOptions& options)
{
    if (!first.xyz.empty() && !options.depthKind) {
        if (auto kind = detectDepthKind(first.xyz, first.depth)) {
            if (*kind != info_.camera.depthKind && info_.camera.source < IntrinsicsSource::Sidecar) {
                info_.warnings.push_back("the XYZ plane shows " + depthKindName(*kind) +
                                         " depth; using it instead of " +
                                         depthKindName(info_.camera.depthKind));
                info_.camera.depthKind = *kind;
            }
        }
    }
    if (info_.camera.source > IntrinsicsSource::Preset)
        return;
    std::optional<IntrinsicsEstimate> est;
    std::string what;
    if (!first.xyz.empty()) {
        est = estimateIntrinsicsFromXyz(first.xyz);
        what = "XYZ plane of frame 0";
    } else if (!first.points.empty()) {
        est = estimateIntrinsics(frameCloud(first));
        what = "points of frame 0";
    }
    if (!est)
        return;
    if (est->rmsPixels > 2.0) {
        info_.warnings.push_back("intrinsics estimated from the " + what + " fit badly (" +
                                 std::to_string(est->rmsPixels) + " px rms); kept " +
                                 info_.camera.sourceDetail);
        return;
    }
    info_.camera.K = est->K;
    info_.camera.distortion = {};
    info_.camera.source = IntrinsicsSource::Estimated;
    std::ostringstream os;
    os << "least squares on the " << what << ", " << est->samples << " pixels, residual "
       << est->rmsPixels << " px";
    info_.camera.sourceDetail = os.str();
}

CameraModel Recording::cameraFor(int width, int height) const
{
    if (width == info_.camera.width && height == info_.camera.height)
        return info_.camera;
    if (info_.camera.source == IntrinsicsSource::Preset)
        if (auto p = presetForSize(width, height)) {
            CameraModel c = p->camera;
            c.depthKind = info_.camera.depthKind;
            return c;
        }
    return info_.camera.scaledTo(width, height);
}

namespace detail {
std::string frameContext(const std::string& file, int frame, std::uint64_t offset)
{
    return file + ": frame " + std::to_string(frame) + " at byte offset " + std::to_string(offset);
}
} // namespace detail

} // namespace tofmpi
