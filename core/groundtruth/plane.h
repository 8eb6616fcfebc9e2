#pragma once
/// @file plane.h
/// Planes and the point sets they are fitted to. A plane is n . p + d = 0 with |n| = 1;
/// point sets are structure-of-arrays copies of the valid points of an organized cloud that
/// keep each point's pixel index, so results map straight back to the depth image.

#include "geometry/cloud.h"

#include <QJsonObject>

#include <opencv2/core/mat.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace tofmpi {

struct Frame;

struct Plane {
    Eigen::Vector3d normal{0, -1, 0};
    double d = 0;

    double distance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
    /// Same plane with the normal pointing towards the camera (origin on the positive side).
    Plane towardsCamera() const;
    /// Angle between the plane normal and +-axis, degrees (0..90).
    double angleToAxisDeg(const Eigen::Vector3d& axis) const;
    /// Angle between two planes' normals, ignoring their sign, degrees (0..90).
    static double angleBetweenDeg(const Plane& a, const Plane& b);
    /// Plane through three points; false if they are (nearly) collinear.
    static bool fromPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, Plane& out);
};

/// std::vector whose resize() leaves new elements uninitialised (for buffers that are written
/// right away: avoids clearing megabytes per frame).
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    using std::allocator<T>::allocator;
    template <typename U>
    void construct(U* p) noexcept
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
template <typename T>
using RawVector = std::vector<T, DefaultInitAllocator<T>>;

/// Valid points of a cloud in structure-of-arrays form (float, metres).
struct PointSet {
    RawVector<float> x, y, z;
    RawVector<std::uint32_t> pixel; ///< index into the organized cloud
    int width = 0, height = 0;

    std::size_t size() const { return x.size(); }
    Eigen::Vector3d point(std::size_t i) const { return {x[i], y[i], z[i]}; }
    static PointSet fromCloud(const PointCloud& cloud);
    /// Valid pixels of a depth image (mm, float or uint16) back-projected with a ray table.
    static PointSet fromDepth(const cv::Mat& depthMm, const RayTable& rays);
    /// Valid points of a frame: its own points (PCD sources), else its depth back-projected
    /// with its camera.
    static PointSet fromFrame(const Frame& frame);
    /// The subset given by indices into this set.
    PointSet subset(const std::vector<std::uint32_t>& indices) const;
    PointSet subset(const RawVector<std::uint32_t>& indices) const;
};

/// Least-squares plane (total least squares: the normal is the eigenvector of the smallest
/// eigenvalue of the covariance). The normal keeps the orientation of `orientLike`. Returns
/// false for fewer than 3 points or a degenerate set.
bool fitPlaneLeastSquares(const PointSet& pts, const std::vector<std::uint32_t>& indices,
                          const Plane& orientLike, Plane& out);

/// {"normal": [x, y, z], "d": d}
QJsonObject planeToJson(const Plane& plane);

/// Number of points within `threshold` of the plane (vectorised).
std::size_t countWithin(const float* x, const float* y, const float* z, std::size_t n, const Plane& plane,
                        float threshold);

/// Indices (into pts) of the points within `threshold` of the plane.
std::vector<std::uint32_t> planeInliers(const PointSet& pts, const Plane& plane, double threshold);
std::vector<std::uint32_t> planeInliers(const PointSet& pts, const std::vector<std::uint32_t>& among,
                                        const Plane& plane, double threshold);
std::vector<std::uint32_t> planeInliers(const PointSet& pts, const RawVector<std::uint32_t>& among,
                                        const Plane& plane, double threshold);
/// RMS distance to the plane of the given points (metres).
double planeRms(const PointSet& pts, const std::vector<std::uint32_t>& indices, const Plane& plane);

} // namespace tofmpi
