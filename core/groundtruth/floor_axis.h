#pragma once
/// @file floor_axis.h
/// Finding the floor of a frame without being told the camera's pitch or roll.
///
/// Floors, desks, tables and box tops are parallel: they share the floor's normal, and walls
/// and the sides of furniture are perpendicular to it. The estimator fits a small plane to
/// every window of 2 x 2 pixel blocks (from the blocks' point moments, without the points whose
/// depth stands apart from their row neighbours: phase-unwrapping errors, flying pixels), keeps the windows whose
/// normal is that of a floor seen by a camera pitched -15..60 deg (down positive) and rolled up to +-25 deg
/// (with a margin), and takes the densest direction of their normals (a pitch/roll histogram,
/// then a shrinking-window mean). Along that direction the horizontal windows fall into groups
/// by height below the camera: desks and box tops nearer, the floor farthest. The floor is the
/// farthest group with enough support; its plane is a least-squares fit to its windows, refitted
/// on the windows that lie on it (so MPI-bent floor near walls does not tilt it).
///
/// Conventions: the axis points up (towards the camera side of the floor) in camera
/// coordinates (x right, y down, z forward); pitch is down-positive, roll positive when the
/// camera's right side is raised; axisFromPitchRoll() and pitchRollOfAxis() convert.

#include "groundtruth/plane.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace tofmpi {

/// The rig orientations the estimator supports (the and curators' rigs).
constexpr double kFloorMaxPitchDeg = 60.0;
constexpr double kFloorMinPitchDeg = -15.0; ///< a camera looking slightly up still sees the floor
constexpr double kFloorMaxRollDeg = 25.0;

/// A horizontal plane seen in the frame (floor, desk, table, box top).
struct HorizontalPlane {
    double heightM = 0;        ///< camera above the plane, along the axis
    std::size_t support = 0;   ///< points (of the sampled windows' blocks, scaled to all points)
};

/// A vertical plane standing on the floor (a wall, the side of a cabinet), seen above the
/// height where the floor's multipath bends it.
struct VerticalPlane {
    Plane plane;             ///< normal towards the camera
    std::size_t support = 0; ///< points (of the sampled windows' blocks, scaled to all points)
    double lowM = 0, highM = 0; ///< the heights above the floor it is seen between
};

struct FloorEstimate {
    bool found = false;
    std::string failure;             ///< why not, for the user (when !found)
    Eigen::Vector3d axis{0, -1, 0};  ///< unit floor normal, up (towards the camera)
    double pitchDeg = 0, rollDeg = 0;
    Plane floor;                     ///< the floor's plane, normal = axis (towards the camera)
    Eigen::Vector3d centroid{0, 0, 0}; ///< centre of the floor's support, metres
    std::size_t support = 0;         ///< points on the floor (estimate)
    std::vector<HorizontalPlane> planes; ///< all horizontal planes, nearest to the camera first
    std::vector<VerticalPlane> walls;    ///< up to three vertical planes, the largest first
};

struct FloorSearch {
    /// When set (non-zero), the floor's orientation is known (a recording's consensus axis):
    /// only the plane along it is chosen, and the estimate keeps this axis.
    Eigen::Vector3d knownAxis{0, 0, 0};
    std::size_t minSupport = 500; ///< fewer floor points is "no floor"
};

/// Estimates the floor of an organized point set (see the file comment). Never throws for
/// degenerate input: `found` is false and `failure` says why.
FloorEstimate estimateFloor(const PointSet& pts, const FloorSearch& search = {});

/// Walls are plumb: the normals of the walls a floor's normal can be held perpendicular to.
/// A wall counts when it is seen over at least kWallMinSpanM of height (a strip seen only just
/// above the floor is tilted by the floor's multipath on its foot, and its tilt is poorly
/// measured) and its normal is within kWallPlumbDeg of perpendicular to `floorNormal`; two
/// walls at least 20 deg apart fix the floor's orientation (their normals' cross product), one
/// fixes it but for a tilt about its own normal. Either is used only when it moves the floor's
/// normal by at most `maxCorrectionDeg` (a larger move means a surface that is not a plumb
/// wall, or a floor that is not level): 0, 1 or 2 normals, the largest walls first.
/// kWallCorrectionUndisplacedDeg: the smaller move allowed on a floor that multipath does not
/// displace (computeGroundTruth).
constexpr double kWallPlumbDeg = 2.0;
constexpr double kWallCorrectionDeg = 0.75;
constexpr double kWallCorrectionUndisplacedDeg = 0.25;
constexpr double kWallMinSpanM = 1.5;
std::vector<Eigen::Vector3d> plumbWallNormals(const std::vector<VerticalPlane>& walls,
                                              const Eigen::Vector3d& floorNormal,
                                              double maxCorrectionDeg = kWallCorrectionDeg);

/// The walls of `walls` that can hold a floor (seen over kWallMinSpanM of height) refitted on
/// all of their points, not the estimator's sample of them (every 2nd pixel at 640 x 480,
/// every 4th at megapixel), which leaves their tilt a few hundredths of a degree off: a few
/// millimetres of floor at the corner. The points 0.5-3 m above `floor` are summed into the
/// estimator's blocks; each wall takes the blocks whose centroid lies within 2 cm of it (the
/// block's mean averages the noise away, so the band does not truncate it) and that face
/// within kWallFacingDeg of its way, and is refitted by least squares, twice. Done where the
/// walls are used (computeGroundTruth), not for every estimate.
constexpr double kWallFacingDeg = 8.0;
void refitWalls(const PointSet& pts, const Plane& floor, std::vector<VerticalPlane>& walls);

/// `normal` made perpendicular to the given wall normals (0, 1 or 2; see plumbWallNormals),
/// with its sign kept.
Eigen::Vector3d perpendicularToWalls(const Eigen::Vector3d& normal, const std::vector<Eigen::Vector3d>& walls);

/// Up axis of a camera pitched down by pitchDeg and rolled by rollDeg:
/// (cos p sin r, -cos p cos r, -sin p).
Eigen::Vector3d axisFromPitchRoll(double pitchDeg, double rollDeg);

/// Pitch and roll (deg) of an up axis (its sign is chosen so that it points up: y < 0, or
/// z < 0 when y is 0); the inverse of axisFromPitchRoll.
void pitchRollOfAxis(const Eigen::Vector3d& axis, double& pitchDeg, double& rollDeg);

/// The axis with the sign that points up in camera coordinates (see pitchRollOfAxis).
Eigen::Vector3d upwardAxis(const Eigen::Vector3d& axis);

} // namespace tofmpi
