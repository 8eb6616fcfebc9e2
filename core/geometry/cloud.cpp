#include "geometry/cloud.h"

#include "common/error.h"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <limits>
#include <list>
#include <mutex>
#include <sstream>

namespace tofmpi {

std::size_t PointCloud::validCount() const
{
    std::size_t n = 0;
    for (const auto& p : points)
        n += isValid(p) ? 1 : 0;
    return n;
}

RayTable::RayTable(const CameraModel& camera) : camera_(camera)
{
    validateCamera(camera, "camera model");
    const int w = camera.width, h = camera.height;
    const std::size_t n = std::size_t(w) * h;
    x_.resize(n);
    y_.resize(n);
    s_.resize(n);
    const auto& K = camera.K;
    if (camera.usesDistortion()) {
        cv::Mat pix(int(n), 1, CV_64FC2);
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u)
                pix.at<cv::Vec2d>(v * w + u) = cv::Vec2d(u, v);
        const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
        const int nc = camera.distortion.model == DistortionModel::Rational ? 8 : 5;
        cv::Mat D(1, nc, CV_64F);
        for (int i = 0; i < nc; ++i)
            D.at<double>(i) = camera.distortion.coeffs[std::size_t(i)];
        cv::Mat und;
        cv::undistortPoints(pix, und, Km, D, cv::noArray(), cv::noArray(),
                            cv::TermCriteria(cv::TermCriteria::COUNT, 20, 0));
        for (std::size_t i = 0; i < n; ++i) {
            const cv::Vec2d q = und.at<cv::Vec2d>(int(i));
            x_[i] = float(q[0]);
            y_[i] = float(q[1]);
        }
    } else {
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                const std::size_t i = std::size_t(v) * w + u;
                x_[i] = float((u - K.cx) / K.fx);
                y_[i] = float((v - K.cy) / K.fy);
            }
    }
    for (std::size_t i = 0; i < n; ++i)
        s_[i] = camera.depthKind == DepthKind::Radial
                    ? float(1.0 / std::sqrt(1.0 + double(x_[i]) * x_[i] + double(y_[i]) * y_[i]))
                    : 1.0f;
}

std::shared_ptr<const RayTable> rayTableFor(const CameraModel& camera)
{
    static std::mutex mutex;
    static std::list<std::shared_ptr<const RayTable>> cache;
    {
        std::lock_guard<std::mutex> lock(mutex);
        for (auto it = cache.begin(); it != cache.end(); ++it)
            if ((*it)->camera().sameGeometry(camera)) {
                auto found = *it;
                cache.erase(it);
                cache.push_front(found);
                return found;
            }
    }
    auto table = std::make_shared<const RayTable>(camera);
    std::lock_guard<std::mutex> lock(mutex);
    cache.push_front(table);
    if (cache.size() > 6)
        cache.pop_back();
    return table;
}

namespace {

void checkSize(const cv::Mat& depth, const RayTable& rays)
{
    if (depth.cols != rays.width() || depth.rows != rays.height()) {
        std::ostringstream os;
        os << "depth image is " << depth.cols << "x" << depth.rows << " but the camera is "
           << rays.width() << "x" << rays.height();
        throwInputError("depth image", os.str());
    }
}

template <typename T>
void backProject(const cv::Mat& depth, const RayTable& rays, PointCloud& out)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float* X = rays.x().data();
    const float* Y = rays.y().data();
    const float* S = rays.s().data();
    const int w = depth.cols;
    for (int v = 0; v < depth.rows; ++v) {
        const T* row = depth.ptr<T>(v);
        Eigen::Vector3f* dst = out.points.data() + std::size_t(v) * w;
        const std::size_t base = std::size_t(v) * w;
        for (int u = 0; u < w; ++u) {
            const float d = float(row[u]);
            if (d > 0 && std::isfinite(d)) {
                const float z = d * 1e-3f * S[base + u];
                dst[u] = Eigen::Vector3f(X[base + u] * z, Y[base + u] * z, z);
            } else {
                dst[u] = Eigen::Vector3f(nan, nan, nan);
            }
        }
    }
}

} // namespace

PointCloud depthToCloud(const cv::Mat& depthMm, const RayTable& rays)
{
    checkSize(depthMm, rays);
    PointCloud out;
    out.width = depthMm.cols;
    out.height = depthMm.rows;
    out.points.resize(std::size_t(out.width) * out.height);
    if (depthMm.type() == CV_32FC1)
        backProject<float>(depthMm, rays, out);
    else if (depthMm.type() == CV_16UC1)
        backProject<uint16_t>(depthMm, rays, out);
    else
        throwInputError("depth image", "unsupported pixel type (expected float32 or uint16 mm)");
    return out;
}

PointCloud depthToCloud(const cv::Mat& depthMm, const CameraModel& camera)
{
    return depthToCloud(depthMm, *rayTableFor(camera));
}

cv::Mat cloudToDepth(const PointCloud& cloud, const RayTable& rays)
{
    if (cloud.width != rays.width() || cloud.height != rays.height() ||
        cloud.points.size() != std::size_t(cloud.width) * cloud.height) {
        std::ostringstream os;
        os << "organized cloud is " << cloud.width << "x" << cloud.height
           << " but the camera is " << rays.width() << "x" << rays.height();
        throwInputError("point cloud", os.str());
    }
    cv::Mat depth(cloud.height, cloud.width, CV_32FC1);
    const float* S = rays.s().data();
    float* dst = depth.ptr<float>(0);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
        const auto& p = cloud.points[i];
        dst[i] = PointCloud::isValid(p) ? float(double(p.z()) * 1e3 / S[i]) : 0.0f;
    }
    return depth;
}

cv::Mat cloudToDepth(const PointCloud& cloud, const CameraModel& camera)
{
    return cloudToDepth(cloud, *rayTableFor(camera));
}

float pointDepthMm(const Eigen::Vector3f& p, DepthKind kind)
{
    if (!PointCloud::isValid(p))
        return 0.0f;
    return kind == DepthKind::Radial ? p.norm() * 1e3f : p.z() * 1e3f;
}

} // namespace tofmpi
