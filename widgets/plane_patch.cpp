// The 3D view's scene pieces that need no VTK: the inlier-class colours and the plane patches.

#include "cloud_view.h"

#include <algorithm>

namespace tofmpi::gui {

float samplePercentile(std::vector<float>& v, double percent, float fallback)
{
    if (v.empty())
        return fallback;
    const auto k = std::min(v.size() - 1, std::size_t(percent / 100.0 * double(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

QRgb pointClassColor(PointClass c)
{
    switch (c) {
    case kClassLoose: return qRgb(255, 160, 40);
    case kClassFloor: return qRgb(60, 200, 255);
    case kClassTight: return qRgb(80, 220, 80);
    case kClassOther: break;
    }
    return qRgb(150, 150, 150);
}

PlanePatch planePatch(const tofmpi::Plane& plane, const tofmpi::PointCloud& cloud,
                      const cv::Mat& mask, const QColor& color)
{
    PlanePatch patch;
    patch.color = color;
    if (mask.empty() || mask.type() != CV_8UC1 || mask.cols != cloud.width ||
        mask.rows != cloud.height || int(cloud.points.size()) != cloud.width * cloud.height)
        return patch;
    const Eigen::Vector3d n = plane.normal.normalized();
    // An in-plane basis: e1 along the camera X projected onto the plane.
    Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - n * n.x();
    if (e1.norm() < 1e-6)
        e1 = Eigen::Vector3d::UnitZ() - n * n.z();
    e1.normalize();
    const Eigen::Vector3d e2 = n.cross(e1).normalized();
    std::vector<float> a, b;
    const int step = std::max(1, int(cloud.points.size() / 40000));
    for (std::size_t i = 0; i < cloud.points.size(); i += std::size_t(step)) {
        const auto& p = cloud.points[i];
        if (!mask.data[i] || !tofmpi::PointCloud::isValid(p))
            continue;
        const Eigen::Vector3d q = p.cast<double>();
        a.push_back(float(q.dot(e1)));
        b.push_back(float(q.dot(e2)));
    }
    if (a.size() < 10)
        return patch;
    std::vector<float> a2 = a, b2 = b;
    const float a0 = samplePercentile(a, 2, 0), a1 = samplePercentile(a2, 98, 0);
    const float b0 = samplePercentile(b, 2, 0), b1 = samplePercentile(b2, 98, 0);
    const Eigen::Vector3d onPlane = -plane.d * n / n.squaredNorm(); // closest point to origin
    auto at = [&](float s, float t) {
        const Eigen::Vector3d base = onPlane - e1 * onPlane.dot(e1) - e2 * onPlane.dot(e2);
        return Eigen::Vector3f((base + e1 * s + e2 * t).cast<float>());
    };
    patch.origin = at(a0, b0);
    patch.point1 = at(a1, b0);
    patch.point2 = at(a0, b1);
    patch.valid = true;
    return patch;
}

} // namespace tofmpi::gui
