#pragma once
/// @file curvature.h
/// The paper's curvature-gradient metric (equation 5), its robust variant, and histograms
/// over [0, 1].
///
/// The metric is taken in the coordinates of a plane (normal towards the camera), where the z
/// of a point is its signed distance to the plane. With R-_i = z_i - zmax, R+_i = z_i - zmin,
///     cg = 1/m sum |R-_i| / (|R-_i| + |R+_i|),
/// and since |R-_i| + |R+_i| = zmax - zmin for every point this equals
///     cg = (zmax - mean z) / (zmax - zmin).
/// A flat plane with symmetric noise gives 0.5; MPI (points pushed away from the camera, to
/// negative z) lengthens the low tail: the mean stays near zmax and cg falls below 0.5.
/// The robust variant uses the low/high percentiles instead of zmin/zmax (clamped to [0, 1]),
/// since min and max are decided by single outliers.
///
/// Which points, and which plane (the definition):
/// - Least squares (the default). The plane is the orthogonal-regression (PCA) plane of the
///   measured points, so it is a function of the surface, not of a random draw:
///   - region "floor": the points are given (the ground-truth engine's floor pixels, valid in
///     every image compared: raw, ground truth and corrected are measured on one pixel set);
///     the plane is their least-squares plane, and since it passes through their centroid the
///     mean z is 0 and cg = zmax / (zmax - zmin).
///   - region "largest plane": RANSAC (any orientation) finds the support; then the plane is
///     refitted by least squares on its inliers, the inliers reselected within the threshold,
///     until the set repeats. The result is the fixed point P = LS({p : |dist(p, P)| <= t})
///     reached from the support; on a surface the band holds whole, every seed reaches the
///     same one. (A cycle between sets takes its largest set.)
/// - Reference: point2plane.py of the paper's code, for comparison with its figures: the cloud
///   divided by the largest coordinate of its third point (the reference's bug; it meant the
///   z maximum), Open3D's segment_plane at 0.175 of that with 100 iterations (whose plane is
///   the least-squares plane of the best hypothesis' inliers, the inliers those of the
///   hypothesis), and a flat set giving 0 (the reference sets the "above" sum to 0.1 when it is
///   0). Open3D's random draws cannot be reproduced: the value depends on the seed, as there.
///   The normal is oriented towards the camera (Open3D leaves its sign to the eigen solver).

#include "groundtruth/plane.h"

#include <QJsonObject>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tofmpi {

struct Frame;
struct CameraModel;

enum class CurvatureDefinition { LeastSquares, Reference };
enum class MetricRegion { Floor, LargestPlane };

const char* curvatureDefinitionName(CurvatureDefinition d); ///< "least-squares", "reference"
const char* metricRegionName(MetricRegion r);               ///< "floor", "largest-plane"
/// Throw Error(Usage) naming the option and the value.
CurvatureDefinition parseCurvatureDefinition(const std::string& s);
MetricRegion parseMetricRegion(const std::string& s);

struct CurvatureParams;
/// Sets the definition and region from the commands' --metric and --region values. The
/// reference definition measures the largest plane: asking it for the floor (`regionGiven`)
/// is Error(Usage), naming `command`.
void setMetricOptions(CurvatureParams& params, const std::string& metric, const std::string& region,
                      bool regionGiven, const std::string& command);

/// point2plane.py's RANSAC distance (of the normalised cloud) and iterations.
constexpr double kReferenceThreshold = 0.175;
constexpr int kReferenceIterations = 100;

struct CurvatureParams {
    CurvatureDefinition definition = CurvatureDefinition::LeastSquares;
    /// Of a frame with a ground truth: its floor pixels (the default), or each image's largest
    /// plane. Lone clouds (no floor) use the largest plane; the reference definition always does.
    MetricRegion region = MetricRegion::Floor;
    int maxRefineRounds = 100;       ///< least-squares / reselect rounds of the largest plane
    double thresholdRelative = 0.02; ///< RANSAC inlier distance / median depth (scale-free)
    double thresholdM = 0;           ///< > 0: absolute distance instead (cloud units)
    int maxIterations = 1000;
    double probability = 0.99;
    std::uint64_t seed = 1;
    int minInliers = 100;
    double lowPercentile = 1.0, highPercentile = 99.0; ///< robust variant
    /// Throws Error(Usage) naming the bad value.
    void validate() const;
};

struct CurvatureResult {
    MetricRegion region = MetricRegion::LargestPlane;
    CurvatureDefinition definition = CurvatureDefinition::LeastSquares;
    Plane plane;                  ///< the metric's plane, normal towards the camera
    std::size_t points = 0;       ///< valid points offered
    std::size_t inliers = 0;      ///< points of the largest plane
    double threshold = 0;         ///< RANSAC distance used (cloud units)
    double curvatureGradient = 0; ///< equation 5
    double robustGradient = 0;    ///< percentiles instead of min / max
    double planeRms = 0;          ///< RMS distance of the inliers to their least-squares plane
    double zMin = 0, zMax = 0, zMean = 0; ///< of the inliers in plane coordinates
    int rounds = 0;               ///< least-squares / reselect rounds
    bool converged = false;       ///< the inlier set repeated (else: maxRefineRounds ran out)
    bool cycled = false;          ///< ... by a cycle of sets (its largest was taken)
};

/// Of the largest plane of a cloud (params.region is not used); `inliers` (when given)
/// receives its points (indices into `points`). Throws Error(InvalidInput) naming `context`
/// when there are too few points or no plane.
CurvatureResult curvatureGradient(const PointSet& points, const CurvatureParams& params,
                                  const std::string& context, std::vector<std::uint32_t>* inliers = nullptr);
/// Of the points `region` (indices into `points`), in their least-squares plane.
CurvatureResult curvatureGradientOfRegion(const PointSet& points, const std::vector<std::uint32_t>& region,
                                          const CurvatureParams& params, const std::string& context);
/// The metric of several clouds of one frame (raw, ground truth, corrected: organized, one
/// size) as params says: region Floor measures each on the pixels of `floorMask` (CV_8UC1 of
/// the clouds' size) valid in all of them; region LargestPlane (or the reference definition)
/// each on its own largest plane. `contexts` name the clouds in errors.
std::vector<CurvatureResult> curvatureGradients(const std::vector<const PointSet*>& clouds, const cv::Mat& floorMask,
                                                const CurvatureParams& params,
                                                const std::vector<std::string>& contexts);
/// Of a frame's valid points (its own points for PCD sources), largest plane.
CurvatureResult curvatureGradient(const Frame& frame, const CurvatureParams& params);
/// Of a depth image (e.g. a ground truth) back-projected with a camera, largest plane.
CurvatureResult curvatureGradient(const cv::Mat& depthMm, const CameraModel& camera,
                                  const CurvatureParams& params, const std::string& context);

/// Equation 5 evaluated literally, point by point (for tests and documentation).
double curvatureGradientLiteral(const std::vector<double>& z);

struct Histogram {
    double lo = 0, hi = 1;
    std::vector<std::size_t> counts; ///< bins of equal width over [lo, hi]; hi falls in the last
    std::size_t n = 0;               ///< values counted (finite ones)
    std::size_t outside = 0;         ///< finite values outside [lo, hi]
    double mean = 0, stddev = 0;     ///< of the finite values (population standard deviation)
};

/// Throws Error(Usage) for bins < 1 or hi <= lo.
Histogram histogram(const std::vector<double>& values, int bins = 10, double lo = 0, double hi = 1);

QJsonObject curvatureToJson(const CurvatureResult& r);
QJsonObject histogramToJson(const Histogram& h);

} // namespace tofmpi
