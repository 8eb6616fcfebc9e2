#include "groundtruth/plane.h"

#include "io/frame.h"

#include <QJsonArray>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>

namespace tofmpi {

Plane Plane::towardsCamera() const
{
    // Camera at the origin: distance(origin) = d must be positive.
    if (d >= 0)
        return *this;
    return {-normal, -d};
}

double Plane::angleToAxisDeg(const Eigen::Vector3d& axis) const
{
    const double c = std::min(1.0, std::abs(normal.dot(axis.normalized())));
    return std::acos(c) * 180.0 / M_PI;
}

double Plane::angleBetweenDeg(const Plane& a, const Plane& b)
{
    const double c = std::min(1.0, std::abs(a.normal.dot(b.normal)));
    return std::acos(c) * 180.0 / M_PI;
}

bool Plane::fromPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       Plane& out)
{
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (!(len > 1e-12))
        return false;
    n /= len;
    out.normal = n;
    out.d = -n.dot(a);
    return true;
}

QJsonObject planeToJson(const Plane& p)
{
    QJsonObject o;
    o["normal"] = QJsonArray{p.normal.x(), p.normal.y(), p.normal.z()};
    o["d"] = p.d;
    return o;
}

PointSet PointSet::fromCloud(const PointCloud& cloud)
{
    PointSet s;
    s.width = cloud.width;
    s.height = cloud.height;
    const std::size_t n = cloud.validCount();
    s.x.reserve(n);
    s.y.reserve(n);
    s.z.reserve(n);
    s.pixel.reserve(n);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        const auto& p = cloud.points[i];
        if (!PointCloud::isValid(p) || !std::isfinite(p.x()) || !std::isfinite(p.y()))
            continue;
        s.x.push_back(p.x());
        s.y.push_back(p.y());
        s.z.push_back(p.z());
        s.pixel.push_back(std::uint32_t(i));
    }
    return s;
}

PointSet PointSet::fromDepth(const cv::Mat& depthMm, const RayTable& rays)
{
    cv::Mat depth = depthMm;
    if (depth.type() != CV_32FC1)
        depthMm.convertTo(depth, CV_32F);
    PointSet s;
    s.width = depth.cols;
    s.height = depth.rows;
    const std::size_t n = depth.total();
    s.x.resize(n + 1); // one spare slot: every pixel is written, the valid ones kept
    s.y.resize(n + 1);
    s.z.resize(n + 1);
    s.pixel.resize(n + 1);
    const float* D = depth.ptr<float>(0);
    const float* X = rays.x().data();
    const float* Y = rays.y().data();
    const float* S = rays.s().data();
    float *ox = s.x.data(), *oy = s.y.data(), *oz = s.z.data();
    std::uint32_t* op = s.pixel.data();
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float d = D[i];
        const float z = d * 1e-3f * S[i];
        ox[k] = X[i] * z;
        oy[k] = Y[i] * z;
        oz[k] = z;
        op[k] = std::uint32_t(i);
        k += std::size_t(d > 0 && d < 1e30f); // also rejects NaN and infinity
    }
    s.x.resize(k);
    s.y.resize(k);
    s.z.resize(k);
    s.pixel.resize(k);
    return s;
}

PointSet PointSet::fromFrame(const Frame& frame)
{
    return frame.points.empty() ? fromDepth(frame.depth, *rayTableFor(frame.camera))
                                : fromCloud(frameCloud(frame));
}

namespace {
template <typename Indices>
PointSet subsetOf(const PointSet& from, const Indices& indices)
{
    PointSet s;
    s.width = from.width;
    s.height = from.height;
    s.x.resize(indices.size());
    s.y.resize(indices.size());
    s.z.resize(indices.size());
    s.pixel.resize(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const std::uint32_t i = indices[k];
        s.x[k] = from.x[i];
        s.y[k] = from.y[i];
        s.z[k] = from.z[i];
        s.pixel[k] = from.pixel[i];
    }
    return s;
}
} // namespace

PointSet PointSet::subset(const std::vector<std::uint32_t>& indices) const { return subsetOf(*this, indices); }

PointSet PointSet::subset(const RawVector<std::uint32_t>& indices) const { return subsetOf(*this, indices); }

bool fitPlaneLeastSquares(const PointSet& pts, const std::vector<std::uint32_t>& indices,
                          const Plane& orientLike, Plane& out)
{
    if (indices.size() < 3)
        return false;
    // One pass of moments about a reference point (the first point): exact enough in double
    // and half the memory traffic of a two-pass fit.
    const std::uint32_t i0 = indices.front();
    const double ox = pts.x[i0], oy = pts.y[i0], oz = pts.z[i0];
    double sw = 0, sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
    for (std::uint32_t i : indices) {
        const double dx = pts.x[i] - ox, dy = pts.y[i] - oy, dz = pts.z[i] - oz;
        sw += 1;
        sx += dx;
        sy += dy;
        sz += dz;
        xx += dx * dx;
        xy += dx * dy;
        xz += dx * dz;
        yy += dy * dy;
        yz += dy * dz;
        zz += dz * dz;
    }
    if (!(sw > 0))
        return false;
    const double cx = sx / sw, cy = sy / sw, cz = sz / sw;
    Eigen::Matrix3d C;
    C(0, 0) = xx / sw - cx * cx;
    C(0, 1) = C(1, 0) = xy / sw - cx * cy;
    C(0, 2) = C(2, 0) = xz / sw - cx * cz;
    C(1, 1) = yy / sw - cy * cy;
    C(1, 2) = C(2, 1) = yz / sw - cy * cz;
    C(2, 2) = zz / sw - cz * cz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    if (es.info() != Eigen::Success)
        return false;
    if (!(es.eigenvalues()(1) > 1e-18)) // all points on a line
        return false;
    Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
    if (n.dot(orientLike.normal) < 0)
        n = -n;
    out.normal = n;
    out.d = -n.dot(Eigen::Vector3d(cx + ox, cy + oy, cz + oz));
    return std::isfinite(out.d);
}

__attribute__((target_clones("avx2", "default")))
std::size_t countWithin(const float* X, const float* Y, const float* Z, std::size_t n, const Plane& p,
                        float t)
{
    const float nx = float(p.normal.x()), ny = float(p.normal.y()), nz = float(p.normal.z());
    const float d = float(p.d);
    std::size_t c = 0;
    for (std::size_t i = 0; i < n; ++i)
        c += std::abs(nx * X[i] + ny * Y[i] + nz * Z[i] + d) <= t ? 1 : 0;
    return c;
}

namespace {
__attribute__((target_clones("avx2", "default")))
void withinFlags(const float* X, const float* Y, const float* Z, std::size_t n, float nx, float ny,
                 float nz, float d, float t, std::uint8_t* flags)
{
    for (std::size_t i = 0; i < n; ++i)
        flags[i] = std::abs(nx * X[i] + ny * Y[i] + nz * Z[i] + d) <= t;
}
} // namespace

std::vector<std::uint32_t> planeInliers(const PointSet& pts, const Plane& plane, double threshold)
{
    const std::size_t n = pts.size();
    std::unique_ptr<std::uint8_t[]> flags(new std::uint8_t[n]); // no zero-fill: written below
    withinFlags(pts.x.data(), pts.y.data(), pts.z.data(), n, float(plane.normal.x()),
                float(plane.normal.y()), float(plane.normal.z()), float(plane.d), float(threshold),
                flags.get());
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
        count += flags[i];
    // Branch-free compaction; one spare slot takes the writes after the last inlier.
    std::vector<std::uint32_t> out(count + 1);
    std::uint32_t* o = out.data();
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        o[k] = std::uint32_t(i);
        k += flags[i];
    }
    out.pop_back();
    return out;
}

namespace {
template <typename Indices>
std::vector<std::uint32_t> inliersAmong(const PointSet& pts, const Indices& among, const Plane& plane,
                                        double threshold)
{
    // Branch-free (points near the threshold come and go in no pattern); one spare slot.
    std::vector<std::uint32_t> out(among.size() + 1);
    const float nx = float(plane.normal.x()), ny = float(plane.normal.y()), nz = float(plane.normal.z());
    const float d = float(plane.d), t = float(threshold);
    const float *X = pts.x.data(), *Y = pts.y.data(), *Z = pts.z.data();
    std::uint32_t* o = out.data();
    std::size_t k = 0;
    for (std::uint32_t i : among) {
        o[k] = i;
        k += std::size_t(std::abs(nx * X[i] + ny * Y[i] + nz * Z[i] + d) <= t);
    }
    out.resize(k);
    return out;
}
} // namespace

std::vector<std::uint32_t> planeInliers(const PointSet& pts, const std::vector<std::uint32_t>& among,
                                        const Plane& plane, double threshold)
{
    return inliersAmong(pts, among, plane, threshold);
}

std::vector<std::uint32_t> planeInliers(const PointSet& pts, const RawVector<std::uint32_t>& among,
                                        const Plane& plane, double threshold)
{
    return inliersAmong(pts, among, plane, threshold);
}

double planeRms(const PointSet& pts, const std::vector<std::uint32_t>& indices, const Plane& plane)
{
    if (indices.empty())
        return 0;
    double s = 0;
    for (std::uint32_t i : indices) {
        const double r = plane.distance(pts.point(i));
        s += r * r;
    }
    return std::sqrt(s / double(indices.size()));
}

} // namespace tofmpi
