#include "geometry/estimate.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tofmpi {

namespace {

/// Accumulates the normal equations of t = f * a + c.
struct LineFit {
    double saa = 0, sa = 0, sta = 0, st = 0, stt = 0, n = 0;
    void add(double a, double t)
    {
        saa += a * a;
        sa += a;
        sta += t * a;
        st += t;
        stt += t * t;
        n += 1;
    }
    bool solve(double& f, double& c) const
    {
        const double det = saa * n - sa * sa;
        if (n < 3 || std::abs(det) < 1e-12 * std::max(1.0, saa * n))
            return false;
        f = (sta * n - sa * st) / det;
        c = (saa * st - sa * sta) / det;
        return std::isfinite(f) && std::isfinite(c) && f > 0;
    }
    /// Sum of squared residuals for the solution.
    double sse(double f, double c) const
    {
        return stt + f * f * saa + c * c * n - 2 * f * sta - 2 * c * st + 2 * f * c * sa;
    }
};

template <typename Get>
std::optional<IntrinsicsEstimate> fit(int w, int h, Get get)
{
    LineFit fu, fv;
    int uMin = w, uMax = -1, vMin = h, vMax = -1;
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            double X, Y, Z;
            if (!get(u, v, X, Y, Z) || !(Z > 0) || !std::isfinite(X) || !std::isfinite(Y))
                continue;
            fu.add(X / Z, u);
            fv.add(Y / Z, v);
            uMin = std::min(uMin, u);
            uMax = std::max(uMax, u);
            vMin = std::min(vMin, v);
            vMax = std::max(vMax, v);
        }
    if (fu.n < 100 || uMax - uMin < w / 4 || vMax - vMin < h / 4)
        return std::nullopt;
    IntrinsicsEstimate e;
    if (!fu.solve(e.K.fx, e.K.cx) || !fv.solve(e.K.fy, e.K.cy))
        return std::nullopt;
    e.samples = std::size_t(fu.n);
    const double sse = std::max(0.0, fu.sse(e.K.fx, e.K.cx)) + std::max(0.0, fv.sse(e.K.fy, e.K.cy));
    e.rmsPixels = std::sqrt(sse / (2 * fu.n));
    return e;
}

} // namespace

std::optional<IntrinsicsEstimate> estimateIntrinsics(const PointCloud& cloud)
{
    if (cloud.points.size() != std::size_t(cloud.width) * cloud.height || cloud.height < 2)
        return std::nullopt;
    return fit(cloud.width, cloud.height, [&](int u, int v, double& X, double& Y, double& Z) {
        const auto& p = cloud.points[std::size_t(v) * cloud.width + u];
        X = p.x();
        Y = p.y();
        Z = p.z();
        return PointCloud::isValid(p);
    });
}

std::optional<IntrinsicsEstimate> estimateIntrinsicsFromXyz(const cv::Mat& xyz)
{
    if (xyz.empty() || xyz.type() != CV_16SC3)
        return std::nullopt;
    return fit(xyz.cols, xyz.rows, [&](int u, int v, double& X, double& Y, double& Z) {
        const cv::Vec3s p = xyz.at<cv::Vec3s>(v, u);
        X = p[0];
        Y = p[1];
        Z = p[2];
        // int16 mm quantization makes rays of very near points noisy; they still average out.
        return p[2] > 0;
    });
}

std::optional<DepthKind> detectDepthKind(const cv::Mat& xyz, const cv::Mat& depthMm)
{
    if (xyz.empty() || xyz.type() != CV_16SC3 || depthMm.size() != xyz.size())
        return std::nullopt;
    cv::Mat depth;
    depthMm.convertTo(depth, CV_32F);
    std::vector<float> radialErr, zErr;
    const int step = std::max(1, int(xyz.total() / 20000));
    for (int i = 0; i < int(xyz.total()); i += step) {
        const cv::Vec3s p = xyz.at<cv::Vec3s>(i);
        const float d = depth.at<float>(i);
        if (p[2] <= 0 || !(d > 0))
            continue;
        const float r = std::sqrt(float(p[0]) * p[0] + float(p[1]) * p[1] + float(p[2]) * p[2]);
        radialErr.push_back(std::abs(r - d));
        zErr.push_back(std::abs(float(p[2]) - d));
    }
    if (radialErr.size() < 50)
        return std::nullopt;
    auto median = [](std::vector<float>& v) {
        std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    return median(radialErr) <= median(zErr) ? DepthKind::Radial : DepthKind::Z;
}

} // namespace tofmpi
