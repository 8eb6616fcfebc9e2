#include "cli/commands.h"

#include "common/error.h"
#include "geometry/presets.h"
#include "geometry/sidecar.h"
#include "io/interleaved.h"

#include <iostream>
#include <sstream>

namespace tofmpi::cli {


std::string exitCodesHelp()
{
    return "Exit codes: 0 success, 1 internal error, 2 bad command line or parameter,\n"
           "            3 input missing, unreadable or corrupt, 4 output cannot be written,\n"
           "            5 finished, but some frames failed (commands over many frames),\n"
           "            6 cancelled (train: by SIGINT or SIGTERM; its checkpoint is kept).";
}

void addOpenOptions(Args& a)
{
    std::string presets;
    for (const auto& p : cameraPresets())
        presets += (presets.empty() ? "" : ", ") + p.name;
    a.option("format", "NAME", "force the recording format: " + formatNames(), "auto")
        .option("width", "W", "image width (headerless planes, unorganized PCD)")
        .option("height", "H", "image height (headerless planes, unorganized PCD)")
        .option("type", "PLANE", "plane type of headerless files: depth, ab, confidence, xyz", "depth")
        .option("intrinsics", "FX,FY,CX,CY", "camera intrinsics in pixels (overrides everything)")
        .option("distortion", "K1,K2,P1,P2,K3[,K4,K5,K6]", "distortion with --intrinsics")
        .option("camera-json", "FILE", "camera JSON file (same keys as the .camera.json sidecar)")
        .option("camera-preset", "NAME", "nominal camera preset: " + presets)
        .option("depth-kind", "z|radial", "what depth pixels measure (default: from the format)")
        .option("pcd-unit", "METRES", "size of one PCD coordinate unit in metres", "1")
        .option("topic", "NAME", "depth topic of a ROS recording (default: the one that looks like depth)")
        .option("packing", "D-C-A", "bits of depth-confidence-AB of interleaved dumps: " + interleavedPackingNames(),
                "16-8-16")
        .option("ab-shift", "PX", "AB displacement along the rows of interleaved dumps to undo (default: " +
                                      std::to_string(kSampleDumpAbShiftPx) + " for 16-8-16 512x512 dumps, as ADI's "
                                      "samples, else 0)");
}

OpenOptions openOptionsFrom(const Args& a)
{
    OpenOptions o;
    o.format = parseFormat(a.str("format"));
    if (a.has("width"))
        o.width = int(a.integer("width", 1, 16384));
    if (a.has("height"))
        o.height = int(a.integer("height", 1, 16384));
    o.rawType = parseRawPlaneType(a.str("type"));
    if (a.has("intrinsics")) {
        const auto v = a.numbers("intrinsics");
        if (v.size() != 4)
            throwUsageError("--intrinsics needs 4 numbers FX,FY,CX,CY");
        CameraModel c;
        c.K = {v[0], v[1], v[2], v[3]};
        if (!(c.K.fx > 0) || !(c.K.fy > 0))
            throwUsageError("--intrinsics: focal lengths must be positive");
        if (a.has("distortion")) {
            const auto d = a.numbers("distortion");
            if (d.size() != 5 && d.size() != 8)
                throwUsageError("--distortion needs 5 (Brown-Conrady) or 8 (rational) numbers");
            c.distortion.model = d.size() == 5 ? DistortionModel::BrownConrady : DistortionModel::Rational;
            for (std::size_t i = 0; i < d.size(); ++i)
                c.distortion.coeffs[i] = d[i];
        }
        c.sourceDetail = "--intrinsics";
        o.camera = c;
    } else if (a.has("distortion")) {
        throwUsageError("--distortion needs --intrinsics");
    }
    if (a.has("camera-json")) {
        if (o.camera)
            throwUsageError("give either --intrinsics or --camera-json, not both");
        bool hasKind = false;
        o.camera = readCameraJson(a.str("camera-json"), &hasKind);
        if (hasKind && !a.has("depth-kind"))
            o.depthKind = o.camera->depthKind;
    }
    if (a.has("camera-preset"))
        o.cameraPreset = cameraPreset(a.str("camera-preset")).name;
    if (a.has("depth-kind"))
        o.depthKind = parseDepthKind(a.str("depth-kind"));
    o.pcdUnitMetres = a.real("pcd-unit");
    if (!(o.pcdUnitMetres > 0))
        throwUsageError("--pcd-unit must be positive");
    o.interleavedPacking = parseInterleavedPacking(a.str("packing")).name();
    if (a.has("topic"))
        o.topic = a.str("topic");
    if (a.has("ab-shift"))
        o.abShiftPx = int(a.integer("ab-shift", 0, 16384));
    return o;
}

std::unique_ptr<Recording> openForCli(const std::string& path, const Args& a)
{
    auto rec = openRecording(path, openOptionsFrom(a));
    for (const auto& w : rec->info().warnings)
        std::cerr << "warning: " << w << "\n";
    return rec;
}

} // namespace tofmpi::cli
