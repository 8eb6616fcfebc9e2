#pragma once
/// @file params.h
/// Parameters of the two-stage ground-plane rectification, with units, presets and validation.
///
/// Presets:
///  - `paper` (default): the paper's numbers read as centimetres - loose 0.017 m / 20 deg,
///    tight 0.013 m / 15 deg - with the robust engine (mode `robust`). The paper prints
///    "1.7" and "1.3" without a unit; its reference code works in metres, where 1.7 m would
///    accept almost everything, so centimetres are the only reading that makes the two stages
///    differ as the text describes.
///  - `reference`: what the public reference code really runs (ddd_plane_extr_from_pcd.cpp):
///    loose 0.13 m / 20 deg, tight 0.03 m / 23 deg, at most 1,000 iterations, both stages on
///    the full cloud with PCL's perpendicular-plane RANSAC, least-squares optimisation, and
///    orthogonal projection with truncating re-projection (mode `reference`), for reproducing
///    datasets made with it. It keeps the camera's -Y as the floor axis, as that code did.
///
/// The floor axis (`axisSource`): `auto` (the paper preset's default) estimates the floor's
/// orientation from the frame (floor_axis.h) and rectifies the floor, never a desk above it;
/// `camera` is the camera's -Y; `user` is `axis` as given (--axis, --axis-pitch/--axis-roll);
/// `recording` is `axis` as the consensus of a recording's frames (the floor plane is still
/// located in each frame).

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

class QJsonObject;

namespace tofmpi {

/// How the ground truth is made.
enum class GtMode {
    Robust,    ///< fast RANSAC, normal + connectivity filtered loose inliers, MPI-aware refinement
    Plain,     ///< the method as written: tight plane on the loose inliers, least squares
    Reference, ///< the reference code: PCL, independent fits on the full cloud (see above)
    Physical,  ///< the robust floor, then its one-bounce multipath removed (physical_gt.h)
};

/// How loose inliers are moved onto the tight plane.
enum class ProjectionMode {
    Ray,                  ///< depth where the pixel's ray meets the plane: no holes, no collisions
    OrthogonalTruncating, ///< the reference code: orthogonal projection, (int) re-projection
};

/// Where the floor axis comes from (see the file comment).
enum class AxisSource { Auto, Camera, User, Recording };

struct GroundTruthParams {
    double looseThresholdM = 0.017; ///< stage 1 inlier distance, metres
    double looseAngleDeg = 20.0;    ///< stage 1: plane normal within this of +-axis
    double tightThresholdM = 0.013; ///< stage 2 inlier distance, metres
    double tightAngleDeg = 15.0;    ///< stage 2: plane normal within this of +-axis
    Eigen::Vector3d axis{0, 1, 0};  ///< expected floor normal in camera coordinates (sign free)
    AxisSource axisSource = AxisSource::Auto; ///< `axis` is used for User and Recording only
    int maxIterations = 1000;       ///< RANSAC hypotheses per stage at most
    double probability = 0.99;      ///< RANSAC success probability (adaptive stop)
    std::uint64_t seed = 1;
    int minInliers = 500;           ///< fewer tight inliers is "no floor found"
    GtMode mode = GtMode::Robust;
    bool tightOnLooseInliers = true; ///< false: stage 2 on the whole cloud (reference code)
    ProjectionMode projection = ProjectionMode::Ray;
    double maxNormalDisagreementDeg = 5.0; ///< loose vs tight normal; more is reported
    // Robust mode only.
    double normalAngleDeg = 35.0; ///< loose inliers whose local normal deviates more are dropped
    int normalWindow = 8;         ///< pixels: block size of the local normals and the refinement grid
    int refineWindow = 0;         ///< pixels: residual smoothing window (0 = image width / 25)
    double refineRejectSigma = 2.0; ///< one-sided rejection, in noise units of the window mean

    /// Throws Error(Usage) naming the first bad value (thresholds > 0, 0 < angles < 90,
    /// finite numbers, probability in (0, 1), iterations >= 1, axis not zero...).
    void validate() const;
};

/// `paper` or `reference` (case-insensitive); throws Error(Usage) otherwise.
GroundTruthParams groundTruthPreset(const std::string& name);
std::vector<std::string> groundTruthPresetNames();

/// The floor normal of a camera pitched down by `pitchDeg` (0 = camera -Y).
Eigen::Vector3d axisFromPitch(double pitchDeg);

/// auto, camera, user, recording; parse throws Error(Usage) naming the known ones.
std::string axisSourceName(AxisSource s);
AxisSource parseAxisSource(const std::string& text);

/// Sets the mode with the stage-2 input and projection it brings: the reference mode runs both
/// stages on the full cloud and projects orthogonally, the others fit stage 2 on the loose
/// inliers and project along the rays.
void setGtMode(GroundTruthParams& p, GtMode mode);

std::string gtModeName(GtMode m);
GtMode parseGtMode(const std::string& text);
std::string projectionName(ProjectionMode m);
ProjectionMode parseProjection(const std::string& text);

/// JSON form (project files, result metadata) and back; `context` names the source in errors.
QJsonObject paramsToJson(const GroundTruthParams& p);
GroundTruthParams paramsFromJson(const QJsonObject& o, const std::string& context);

} // namespace tofmpi
