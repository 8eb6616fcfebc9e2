#include "cli/commands.h"

#include "common/error.h"
#include "synth/synth.h"

#include <iostream>

namespace tofmpi::cli {

int runSynth(const std::vector<std::string>& argv)
{
    const SynthParams d;
    auto num = [](double v) {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.')
            s.pop_back();
        return s;
    };
    Args a("tofmpi synth",
           "Write a ray-cast ToF SDK .bin recording of a room (floor, walls, boxes) with multipath,\n"
           "sensor noise and holes, plus sidecars: FILE.camera.json (intrinsics), FILE.truth.json\n"
           "(per-frame true floor plane and pose) and FILE.truth.bin (true depth; surface labels in\n"
           "its AB plane). Multipath is a bending near concave corners (--mpi-model heuristic), or the\n"
           "one-bounce light transport of a pulsed camera with a co-located source over Lambertian\n"
           "surfaces (physical: the floor reads too far everywhere, most near bright walls; its\n"
           "noise follows the returned energy; the truth holds the bias per pixel and the albedos).");
    a.option("out", "FILE", "output recording (.bin)")
        .option("frames", "N", "number of frames", std::to_string(d.frames))
        .option("seed", "S", "random seed", std::to_string(d.seed))
        .option("width", "W", "image width", std::to_string(d.width))
        .option("height", "H", "image height", std::to_string(d.height))
        .option("fov", "DEG", "horizontal field of view", num(d.hfovDeg))
        .option("depth-kind", "z|radial", "what the depth plane stores", depthKindName(d.depthKind))
        .option("camera-height", "M", "camera height above the floor", num(d.cameraHeightM))
        .option("pitch", "DEG", "camera pitch, downwards", num(d.pitchDeg))
        .option("pitch-sweep", "DEG", "pitch change over the sequence", num(d.pitchSweepDeg))
        .option("yaw-sweep", "DEG", "yaw change over the sequence", num(d.yawSweepDeg))
        .option("walk", "M", "forward motion over the sequence", num(d.walkM))
        .option("room-width", "M", "distance between the side walls", num(d.roomWidthM))
        .option("wall-distance", "M", "back wall distance from the start", num(d.wallDistanceM))
        .option("room-height", "M", "ceiling height", num(d.roomHeightM))
        .option("boxes", "N", "boxes on the floor", std::to_string(d.boxes))
        .option("mpi-model", "heuristic|physical", "how multipath is made", mpiModelName(d.mpiModel))
        .option("floor-albedo", "A", "physical: floor albedo", num(d.physical.floorAlbedo))
        .option("wall-albedo", "A", "physical: wall albedo", num(d.physical.wallAlbedo))
        .option("ceiling-albedo", "A", "physical: ceiling albedo", num(d.physical.ceilingAlbedo))
        .option("box-albedo", "A", "physical: box albedo", num(d.physical.boxAlbedo))
        .option("albedo-jitter", "A", "physical: each albedo drawn per frame within +- this", num(d.physical.albedoJitter))
        .option("pulse", "NS", "physical: pulse width of the two-gate camera (0: every return in the window)",
                num(d.physical.pulseNs))
        .option("noise-1m", "M", "physical: range sigma of albedo 0.5 at 1 m (grows as 1 / sqrt(energy))",
                num(d.physical.noiseAtOneMetreM))
        .option("mpi", "MM", "heuristic: MPI bending amplitude at a concave corner", num(d.mpiAmplitudeMm))
        .option("mpi-decay", "M", "heuristic: distance over which the bending falls by 1/e", num(d.mpiDecayM))
        .option("mpi-wall", "FACTOR", "heuristic: wall bending relative to the floor's", num(d.mpiWallFactor))
        .option("noise", "FRACTION", "heuristic: depth noise sigma relative to the range", num(d.noiseRelative))
        .option("holes", "FRACTION", "fraction of isolated invalid pixels", num(d.holeFraction))
        .option("hole-blobs", "N", "small round holes per frame", std::to_string(d.holeBlobs))
        .option("max-range", "M", "sensor range; farther pixels are 0", num(d.maxRangeM))
        .flag("no-ab", "leave the AB plane out")
        .flag("xyz", "add the XYZ plane (int16 mm)")
        .flag("quiet", "print nothing but errors");
    a.epilog(exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (!a.has("out"))
        throw Error(ErrorCode::Usage, "tofmpi synth: --out FILE is required");
    SynthParams p;
    p.frames = int(a.integer("frames", 1, 100000));
    p.seed = std::uint64_t(a.integer("seed", 0, (1ll << 62)));
    p.width = int(a.integer("width", 16, 4096));
    p.height = int(a.integer("height", 16, 4096));
    p.hfovDeg = a.real("fov");
    p.depthKind = parseDepthKind(a.str("depth-kind"));
    p.cameraHeightM = a.real("camera-height");
    p.pitchDeg = a.real("pitch");
    p.pitchSweepDeg = a.real("pitch-sweep");
    p.yawSweepDeg = a.real("yaw-sweep");
    p.walkM = a.real("walk");
    p.roomWidthM = a.real("room-width");
    p.wallDistanceM = a.real("wall-distance");
    p.roomHeightM = a.real("room-height");
    p.boxes = int(a.integer("boxes", 0, 20));
    p.mpiModel = parseMpiModel(a.str("mpi-model"));
    p.physical.floorAlbedo = a.real("floor-albedo");
    p.physical.wallAlbedo = a.real("wall-albedo");
    p.physical.ceilingAlbedo = a.real("ceiling-albedo");
    p.physical.boxAlbedo = a.real("box-albedo");
    p.physical.albedoJitter = a.real("albedo-jitter");
    p.physical.pulseNs = a.real("pulse");
    p.physical.noiseAtOneMetreM = a.real("noise-1m");
    p.mpiAmplitudeMm = a.real("mpi");
    p.mpiDecayM = a.real("mpi-decay");
    p.mpiWallFactor = a.real("mpi-wall");
    p.noiseRelative = a.real("noise");
    p.holeFraction = a.real("holes");
    p.holeBlobs = int(a.integer("hole-blobs", 0, 1000));
    p.maxRangeM = a.real("max-range");
    p.writeAb = !a.has("no-ab");
    p.writeXyz = a.has("xyz");
    const bool quiet = a.has("quiet");
    const SynthOutput out = synthesizeRecording(a.str("out"), p, [&](int done, int total) {
        if (!quiet)
            std::cerr << "\rsynthesized " << done << "/" << total << std::flush;
    });
    if (!quiet)
        std::cerr << "\n"
                  << out.frames << " frames: " << out.recording << "\n  " << out.cameraJson
                  << "\n  " << out.truthJson << "\n  " << out.truthBin << "\n";
    return 0;
}

} // namespace tofmpi::cli
