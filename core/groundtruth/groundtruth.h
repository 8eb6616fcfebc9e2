#pragma once
/// @file groundtruth.h
/// The two-stage RANSAC ground-plane rectification that makes ground truth: one function that
/// the CLI (`tofmpi gt`, `tofmpi metrics`) and the studio both call.
///
/// Stage 1 fits the loose plane (normal within the loose angle of the axis), stage 2 the tight
/// plane on the loose inliers (or the whole cloud), then the tight plane is refined; loose
/// inlier pixels are moved onto it and the result re-projected into a depth image. See
/// params.h for the presets and modes, robust.h for what makes the robust mode robust.

#include "common/cancel.h"
#include "groundtruth/params.h"
#include "groundtruth/plane.h"
#include "io/frame.h"

#include <QJsonObject>

#include <opencv2/core/mat.hpp>

#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace tofmpi {


struct FittedPlane {
    Plane plane;              ///< normal towards the camera
    std::size_t inliers = 0;  ///< points within the stage's threshold
    int iterations = 0;       ///< RANSAC hypotheses drawn
    double angleToAxisDeg = 0;
};

/// A frame whose own floor axis differs more than this from its recording's says so.
constexpr double kFrameAxisToleranceDeg = 3.0;

/// A robust result warns when its MPI-aware refinement finds less than kMinRefinementShare of
/// the tight inliers on the multipath-free envelope, or when multipath displaces more than
/// kMaxDisplacedShare of the floor's windows beyond their noise: then the envelope may have had
/// to follow the displaced floor. Measured on the ray-cast rooms of test_floor_axis over 14
/// seeds (420 frames, MPI 30-70 mm) when the limits were chosen: it flagged all 25 frames off by
/// more than 2.5 mm, and 115 of the 394 good ones. (Since the walls hold level floors, 4 of 3090
/// frames are off by more than 2.5 mm, all flagged; test_floor_axis requires it.)
constexpr double kMinRefinementShare = 0.14;
constexpr double kMaxDisplacedShare = 0.40;

/// The floor axis a result used, and what the frame itself says about its floor.
struct AxisReport {
    Eigen::Vector3d vector{0, -1, 0}; ///< unit, up (towards the camera)
    double pitchDeg = 0, rollDeg = 0;
    std::string source;               ///< user | auto-frame | auto-recording | camera
    double floorHeightM = 0;          ///< camera above the floor plane (from the final plane)
    bool frameEstimated = false;      ///< the frame's own floor orientation was measured
    double framePitchDeg = 0, frameRollDeg = 0; ///< ... and is this (when frameEstimated)
    double frameDisagreementDeg = 0;  ///< between it and `vector`
    std::vector<double> otherPlaneHeightsM; ///< horizontal planes above the floor (desks, boxes)
    int walls = 0; ///< plumb walls that fixed the floor plane's orientation (0-2, plumbWallNormals)
};

/// A surface of the physical mode's scene (physical_gt.h).
struct MpiSurface {
    std::string kind;          ///< floor | wall (vertical: walls, sides of boxes) | other
    Plane plane;               ///< fitted to its corrected points, normal towards the camera
    std::size_t pixels = 0;    ///< pixels assigned to it
    double albedo = 0;         ///< estimated: its relative albedo times the fitted scale
    double albedoSpread = 0;   ///< interquartile range / median of its pixels' estimates
    double flatnessRawMm = 0;  ///< RMS distance of its raw points to their own plane
    double flatnessMm = 0;     ///< ... of its corrected points
    double medianBiasMm = 0;   ///< estimated multipath along the ray, median of its pixels
    bool changed = false;      ///< its depth was corrected in the result
};

/// What the physical mode estimated (empty in the other modes).
struct MpiEstimate {
    bool used = false;
    double scale = 0;          ///< the fitted albedo of the brightest large surface
    double scalePhotometric = 0; ///< ... as the AB image gives it (0: no surface large enough)
    double scaleFlattest = 0;  ///< ... as the flattest corrected surfaces give it alone
    int iterations = 0;
    bool converged = false;
    double lastChangeMm = 0;   ///< largest change of the bias in the last iteration
    std::size_t modelledPixels = 0; ///< valid pixels on a found surface
    std::vector<MpiSurface> surfaces; ///< the floor first
};

struct GroundTruthResult {
    cv::Mat depth;        ///< CV_16UC1 mm: the ground truth (raw depth where not rectified)
    cv::Mat changed;      ///< CV_8UC1, 255 where the depth differs from the raw depth
    cv::Mat correctionMm; ///< CV_32FC1, ground truth - raw where both are valid, else 0
    cv::Mat looseMask;    ///< CV_8UC1, 255 at the loose inliers of stage 1
    cv::Mat tightMask;    ///< CV_8UC1, 255 at the tight inliers of stage 2
    cv::Mat floorMask;    ///< CV_8UC1, 255 at the pixels moved onto the tight plane
    cv::Mat mpiBiasMm;    ///< CV_32FC1 physical mode: the estimated multipath (mm of depth), else empty
    MpiEstimate mpi;      ///< physical mode: the scene, scale and convergence
    FittedPlane loose, tight;
    AxisReport axis;
    double normalsAngleDeg = 0; ///< between the loose and the tight normal
    bool normalsAgree = true;   ///< normalsAngleDeg <= params.maxNormalDisagreementDeg
    std::size_t validPoints = 0;
    std::size_t floorPixels = 0;   ///< pixels of floorMask
    std::size_t changedPixels = 0;
    std::size_t droppedByNormals = 0, droppedByConnectivity = 0; ///< robust mode filters
    std::size_t droppedAtFeet = 0; ///< robust mode: band points at the feet of walls and boxes
    std::size_t refinementPoints = 0; ///< points of the final tight fit
    double floorRmsBeforeMm = 0; ///< raw floor pixels: RMS distance to the tight plane
    double floorRmsAfterMm = 0;  ///< ground-truth floor pixels: RMS distance to the tight plane
    double fillRate = 0;         ///< floor pixels with a valid ground-truth depth
    double noiseRelative = 0;    ///< estimated sigma / depth of the raw frame
    double ms = 0;               ///< wall time of computeGroundTruth
    std::uint64_t seed = 0;
    std::string libraries;       ///< versions of the libraries that shaped the result
    std::vector<std::string> warnings;
    GroundTruthParams params;
};

/// Makes the ground truth of one frame. Deterministic: same frame + same params = bit-identical
/// result. Throws Error(Usage) for bad parameters, Error(InvalidInput) naming the frame for
/// degenerate input (too few valid points) and NoFloorError naming the frame and the reason
/// when it has no plausible floor (see error.h). `cancelled`, when set,
/// is polled between the stages and within the RANSAC loops; when it returns true the run
/// throws Cancelled.
GroundTruthResult computeGroundTruth(const Frame& frame, const GroundTruthParams& params,
                                     const CancelCheck& cancelled = {});

/// Summary of a result as JSON (planes, inlier counts, statistics; no images).
QJsonObject groundTruthSummary(const GroundTruthResult& result);

/// Versions of the libraries used by the engine, e.g. "Eigen 3.4.0, OpenCV 4.6.0, PCL 1.13.0".
std::string engineLibraryVersions();

} // namespace tofmpi
