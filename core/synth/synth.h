#pragma once
/// @file synth.h
/// `tofmpi synth`: ray-cast recordings of a room (floor, walls, ceiling, boxes) with a known
/// floor plane, an MPI-like bending of surfaces near concave corners, depth-proportional sensor
/// noise and holes. One parameter struct and one function, shared by the CLI, the tests and
/// the benchmarks.

#include "geometry/camera.h"
#include "synth/physical.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

/// How multipath is made: today's heuristic bump near concave corners, or the one-bounce
/// simulation of a pulsed camera (physical.h).
enum class MpiModel { Heuristic, Physical };
const char* mpiModelName(MpiModel m); ///< "heuristic", "physical"
/// Throws Error(Usage) naming the value.
MpiModel parseMpiModel(const std::string& s);

struct SynthParams {
    int frames = 12;
    std::uint64_t seed = 1;
    int width = 640, height = 480;
    double hfovDeg = 70.0;          ///< horizontal field of view of the pinhole camera
    /// When valid: the frames are rendered through this camera instead (its intrinsics,
    /// distortion and depth kind; width, height and depthKind must match it), e.g. a real
    /// sensor's, so that synthetic frames can be trained on beside its recordings.
    CameraModel sensor;
    DepthKind depthKind = DepthKind::Radial; ///< what the depth plane stores
    double cameraHeightM = 1.0;     ///< above the floor
    double pitchDeg = 20.0;         ///< downwards
    double pitchSweepDeg = 5.0;     ///< pitch varies by this much over the sequence
    double yawSweepDeg = 16.0;      ///< yaw varies by this much over the sequence
    double walkM = 0.4;             ///< forward motion over the sequence
    double roomWidthM = 4.0;        ///< side walls at +-width/2
    double wallDistanceM = 3.0;     ///< back wall ahead of the start position
    double roomHeightM = 2.6;
    int boxes = 2;
    MpiModel mpiModel = MpiModel::Heuristic;
    PhysicalMpiParams physical;     ///< the physical model's albedos, pulse and grids
    double mpiAmplitudeMm = 40.0;   ///< heuristic: extra range at a concave corner
    double mpiDecayM = 0.15;        ///< e-folding distance of the bending away from the corner
    double mpiWallFactor = 0.5;     ///< walls bend this fraction of the floor's amplitude
    double noiseRelative = 0.003;   ///< sigma as a fraction of the range
    double holeFraction = 0.01;     ///< isolated invalid pixels
    int holeBlobs = 3;              ///< small round holes per frame
    double maxRangeM = 6.0;         ///< beyond it the sensor returns 0
    bool writeAb = true;
    bool writeXyz = false;

    /// Throws Error(Usage) naming the first bad value.
    void validate() const;
    /// The camera of the synthetic sensor: `sensor` when valid, else the pinhole of hfovDeg.
    CameraModel camera() const;
};

/// Surface labels of the truth image.
enum SurfaceLabel : std::uint16_t {
    LabelNone = 0, LabelFloor = 1, LabelBackWall = 2, LabelLeftWall = 3, LabelRightWall = 4,
    LabelCeiling = 5, LabelRearWall = 6, LabelBoxFirst = 10,
};

struct SynthPlane {
    Eigen::Vector3d normal; ///< unit, camera coordinates; n . p + d = 0 on the plane
    double d = 0;
};

struct SynthFrame {
    cv::Mat depth;      ///< CV_16UC1 mm, measured (MPI, noise, holes), in params.depthKind
    cv::Mat trueDepth;  ///< CV_16UC1 mm, exact geometry, same kind (rounded to mm)
    cv::Mat trueDepthF; ///< CV_32FC1 mm, exact geometry, unrounded
    cv::Mat ab;         ///< CV_16UC1 active brightness
    cv::Mat labels;     ///< CV_16UC1 SurfaceLabel per pixel
    cv::Mat mpiMm;      ///< CV_32FC1 MPI bias added along the ray, mm (noise-free)
    /// Albedos of the frame's surfaces (physical model; drawn within the jitter), else 0.
    double floorAlbedo = 0, wallAlbedo = 0, ceilingAlbedo = 0, boxAlbedo = 0;
    SynthPlane floor;   ///< true floor plane in camera coordinates (normal towards the camera)
    double pitchDeg = 0, yawDeg = 0;
    Eigen::Vector3d positionM; ///< camera position in the room (x right, y forward, z up)
};

/// Renders frame `index` of the sequence described by params (deterministic in seed + index).
SynthFrame renderSynthFrame(const SynthParams& params, int index);

struct SynthOutput {
    std::string recording;   ///< the .bin (depth [+ AB] [+ XYZ])
    std::string cameraJson;  ///< <recording>.camera.json
    std::string truthJson;   ///< <recording>.truth.json: params, per-frame floor plane and pose
    std::string truthBin;    ///< <recording>.truth.bin: true depth + surface labels as AB plane
    int frames = 0;
};

/// Writes the recording and its sidecars (each atomically). `progress(done, total)` after each
/// frame. Throws Error(Usage) for bad parameters, Error(Output) for unwritable paths.
SynthOutput synthesizeRecording(const std::string& path, const SynthParams& params,
                                const std::function<void(int, int)>& progress = {});

} // namespace tofmpi
