#pragma once
/// @file cloud.h
/// Depth image <-> organized point cloud. Depth images are CV_32FC1 in millimetres with 0 (or
/// NaN) meaning "no measurement"; clouds are in metres, organized (point index = pixel index
/// v * width + u), invalid points are NaN.

#include "geometry/camera.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <memory>
#include <vector>

namespace tofmpi {

struct PointCloud {
    int width = 0, height = 0;
    std::vector<Eigen::Vector3f> points; ///< width * height entries, NaN = invalid

    std::size_t size() const { return points.size(); }
    static bool isValid(const Eigen::Vector3f& p) { return std::isfinite(p.z()) && p.z() > 0; }
    std::size_t validCount() const;
};

/// Per-pixel unit rays of a camera: a pixel with depth D (mm) back-projects to
/// Z = D * 1e-3 * s, X = x * Z, Y = y * Z. For Z depth s = 1; for radial depth
/// s = 1 / sqrt(1 + x^2 + y^2). (x, y) are undistorted normalized coordinates (OpenCV's
/// iterative undistortion, 20 iterations, when the camera uses distortion).
class RayTable {
public:
    explicit RayTable(const CameraModel& camera);
    const CameraModel& camera() const { return camera_; }
    int width() const { return camera_.width; }
    int height() const { return camera_.height; }
    const std::vector<float>& x() const { return x_; }
    const std::vector<float>& y() const { return y_; }
    const std::vector<float>& s() const { return s_; }

private:
    CameraModel camera_;
    std::vector<float> x_, y_, s_;
};

/// Shared, cached ray table for a camera (thread-safe; a few recent cameras are kept).
std::shared_ptr<const RayTable> rayTableFor(const CameraModel& camera);

/// Depth (CV_32FC1 or CV_16UC1, mm) -> organized cloud in metres. The depth size must equal
/// the camera size; throws Error(InvalidInput) otherwise.
PointCloud depthToCloud(const cv::Mat& depthMm, const RayTable& rays);
PointCloud depthToCloud(const cv::Mat& depthMm, const CameraModel& camera);

/// Organized cloud -> depth (CV_32FC1, mm): the inverse of depthToCloud for every valid point
/// (Z or radial distance, as the camera says). Invalid points give 0.
cv::Mat cloudToDepth(const PointCloud& cloud, const RayTable& rays);
cv::Mat cloudToDepth(const PointCloud& cloud, const CameraModel& camera);

/// Depth of a single point of a Z or radial camera (mm), 0 for invalid points.
float pointDepthMm(const Eigen::Vector3f& p, DepthKind kind);

} // namespace tofmpi
