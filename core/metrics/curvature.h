#pragma once
/// @file curvature.h
/// The paper's curvature-gradient metric (equation 5) on the largest plane of a cloud, its
/// robust variant, and histograms over [0, 1].
///
/// The largest plane is found by RANSAC (any orientation; the best hypothesis is used as it is,
/// like Open3D's segment_plane in the reference code), its normal oriented towards the camera, and the plane's inliers rotated and translated so that the plane is z = 0 (the
/// rotated z of a point is exactly its signed distance to the plane). Then, with
/// R-_i = z_i - zmax and R+_i = z_i - zmin,
///     cg = 1/m sum |R-_i| / (|R-_i| + |R+_i|),
/// and since |R-_i| + |R+_i| = zmax - zmin for every point this equals
///     cg = (zmax - mean z) / (zmax - zmin).
/// A flat plane with symmetric noise gives 0.5; MPI (points pushed away from the camera, to
/// negative z) lengthens the low tail: the mean stays near zmax and cg falls below 0.5.
/// The robust variant uses the low/high percentiles instead of zmin/zmax (clamped to [0, 1]),
/// since min and max are decided by single outliers.

#include "groundtruth/plane.h"

#include <QJsonObject>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <vector>

namespace tofmpi {

struct Frame;
struct CameraModel;

struct CurvatureParams {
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
    Plane plane;                  ///< normal towards the camera
    std::size_t points = 0;       ///< valid points offered
    std::size_t inliers = 0;      ///< points of the largest plane
    double threshold = 0;         ///< RANSAC distance used (cloud units)
    double curvatureGradient = 0; ///< equation 5
    double robustGradient = 0;    ///< percentiles instead of min / max
    double planeRms = 0;          ///< RMS distance of the inliers to their least-squares plane
    double zMin = 0, zMax = 0, zMean = 0; ///< of the inliers in plane coordinates
};

/// Throws Error(InvalidInput) naming `context` when there are too few points or no plane.
CurvatureResult curvatureGradient(const PointSet& points, const CurvatureParams& params,
                                  const std::string& context);
/// Of a frame's valid points (its own points for PCD sources).
CurvatureResult curvatureGradient(const Frame& frame, const CurvatureParams& params);
/// Of a depth image (e.g. a ground truth) back-projected with a camera.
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
