#pragma once
/// @file scene.h
/// A small ray caster for the floor-axis tests and benchmarks, independent of `tofmpi synth`:
/// a camera at any pitch and roll looking into a room corner (a floor meeting two walls, each a
/// concave corner), with boxes and desks (horizontal planes above the floor), MPI that lengthens
/// the floor's and the walls' range near the corners, depth noise proportional to the range and
/// holes; or a scene without a floor (a wall only, a desk seen from above).
///
/// Room coordinates: x right, y forward, z up, floor z = 0. Camera coordinates are OpenCV's.
/// The camera is pitched down by `pitchDeg`, then rolled by `rollDeg` about its optical axis
/// (right side up positive): its floor normal is tofmpi::axisFromPitchRoll(pitch, roll).

#include "geometry/camera.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <vector>

namespace tofmpi::test {

enum SceneLabel : std::uint16_t { SceneNone = 0, SceneFloor = 1, SceneWall = 2, SceneBox = 3, SceneDesk = 4 };

struct SceneParams {
    enum Kind { RoomCorner, WallOnly, DeskFromAbove } kind = RoomCorner;
    int width = 640, height = 480;
    double hfovDeg = 70;
    DepthKind depthKind = DepthKind::Z;
    double pitchDeg = 20, rollDeg = 0, yawDeg = 0;
    double cameraHeightM = 1.2;
    double cornerDistanceM = 4.2; ///< the walls' corner ahead of the camera
    int boxes = 2;
    int desks = 0;                ///< desks (0.72-0.78 m tops with legs) between camera and corner
    double mpiAmplitudeMm = 50;   ///< extra range at a floor-wall corner
    double mpiDecayM = 0.15;
    double noiseRelative = 0.003; ///< sigma / range
    double holeFraction = 0.01;
    std::uint64_t seed = 1;
};

struct SceneFrame {
    cv::Mat depth;      ///< CV_32FC1 mm, measured (MPI, noise, holes)
    cv::Mat trueDepth;  ///< CV_32FC1 mm, exact geometry
    cv::Mat labels;     ///< CV_16UC1 SceneLabel
    CameraModel camera;
    Eigen::Vector3d floorNormal{0, -1, 0}; ///< camera coordinates, up
    double floorD = 0;                     ///< floorNormal . p + floorD = 0 on the floor
};

SceneFrame renderScene(const SceneParams& params);

} // namespace tofmpi::test
