#include "metrics/curvature.h"

#include "common/error.h"
#include "geometry/cloud.h"
#include "groundtruth/ransac.h"
#include "io/frame.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace tofmpi {

void CurvatureParams::validate() const
{
    auto check = [](bool ok, const char* what) {
        if (!ok)
            throwUsageError(std::string("curvature metric: ") + what);
    };
    check(std::isfinite(thresholdRelative) && thresholdRelative > 0 && thresholdRelative < 1,
          "relative threshold must be in (0, 1)");
    check(std::isfinite(thresholdM) && thresholdM >= 0, "absolute threshold must be >= 0");
    check(maxIterations >= 1 && maxIterations <= 1000000, "iterations must be 1..1000000");
    check(std::isfinite(probability) && probability > 0 && probability < 1,
          "probability must be in (0, 1)");
    check(minInliers >= 3, "minimum inliers must be at least 3");
    check(std::isfinite(lowPercentile) && std::isfinite(highPercentile) && lowPercentile >= 0 &&
              highPercentile <= 100 && lowPercentile < highPercentile,
          "percentiles must satisfy 0 <= low < high <= 100");
}

double curvatureGradientLiteral(const std::vector<double>& z)
{
    if (z.empty())
        return 0;
    const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
    double s = 0;
    for (double v : z) {
        const double below = std::abs(v - *mx), above = std::abs(v - *mn);
        s += below + above > 0 ? below / (below + above) : 0.5;
    }
    return s / double(z.size());
}

CurvatureResult curvatureGradient(const PointSet& pts, const CurvatureParams& p, const std::string& ctx)
{
    p.validate();
    CurvatureResult r;
    r.points = pts.size();
    if (pts.size() < std::size_t(std::max(3, p.minInliers)))
        throwInputError(ctx, "has only " + std::to_string(pts.size()) +
                                 " valid points; the curvature metric needs " +
                                 std::to_string(std::max(3, p.minInliers)));
    if (p.thresholdM > 0) {
        r.threshold = p.thresholdM;
    } else {
        std::vector<float> z(pts.z.begin(), pts.z.end());
        std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
        r.threshold = p.thresholdRelative * double(z[z.size() / 2]);
    }
    RansacSettings rs;
    rs.threshold = r.threshold;
    rs.maxAngleDeg = 90; // any orientation: the largest plane
    rs.maxIterations = p.maxIterations;
    rs.probability = p.probability;
    rs.seed = p.seed;
    rs.refineRounds = 0; // the best hypothesis, as Open3D's segment_plane of the reference
    const RansacOutcome fit = ransacPlane(pts, rs);
    if (!fit.found || fit.inliers.size() < std::size_t(p.minInliers))
        throwInputError(ctx, "no plane with " + std::to_string(p.minInliers) + " points within " +
                                 std::to_string(r.threshold) + " found for the curvature metric");
    r.plane = fit.plane.towardsCamera();
    r.inliers = fit.inliers.size();
    // After the rotation that maps the normal to +z and the translation of the plane to z = 0,
    // the z of a point is its signed distance to the plane.
    std::vector<double> z(fit.inliers.size());
    double sum = 0, sum2 = 0;
    for (std::size_t k = 0; k < z.size(); ++k) {
        z[k] = r.plane.distance(pts.point(fit.inliers[k]));
        sum += z[k];
        sum2 += z[k] * z[k];
    }
    const double n = double(z.size());
    r.zMean = sum / n;
    // The plane RMS is taken about the least-squares plane of the inliers (the RANSAC plane
    // through three sample points is a poor reference for a spread).
    Plane ls;
    r.planeRms = fitPlaneLeastSquares(pts, fit.inliers, r.plane, ls) ? planeRms(pts, fit.inliers, ls)
                                                                         : std::sqrt(sum2 / n);
    const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
    r.zMin = *mn;
    r.zMax = *mx;
    const double span = r.zMax - r.zMin;
    r.curvatureGradient = span > 0 ? (r.zMax - r.zMean) / span : 0.5;
    std::sort(z.begin(), z.end());
    auto pct = [&](double q) {
        const double pos = q / 100.0 * (n - 1);
        const std::size_t i = std::size_t(std::floor(pos));
        const double f = pos - double(i);
        return i + 1 < z.size() ? z[i] * (1 - f) + z[i + 1] * f : z.back();
    };
    const double lo = pct(p.lowPercentile), hi = pct(p.highPercentile);
    r.robustGradient = hi > lo ? std::clamp((hi - r.zMean) / (hi - lo), 0.0, 1.0) : 0.5;
    return r;
}

CurvatureResult curvatureGradient(const Frame& frame, const CurvatureParams& p)
{
    return curvatureGradient(PointSet::fromFrame(frame), p, frameContext(frame));
}

CurvatureResult curvatureGradient(const cv::Mat& depthMm, const CameraModel& camera,
                                  const CurvatureParams& p, const std::string& ctx)
{
    return curvatureGradient(PointSet::fromDepth(depthMm, *rayTableFor(camera)), p, ctx);
}

Histogram histogram(const std::vector<double>& values, int bins, double lo, double hi)
{
    if (bins < 1 || bins > 100000)
        throwUsageError("histogram bins must be 1..100000");
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi))
        throwUsageError("histogram range must be finite with hi > lo");
    Histogram h;
    h.lo = lo;
    h.hi = hi;
    h.counts.assign(std::size_t(bins), 0);
    double sum = 0, sum2 = 0;
    for (double v : values) {
        if (!std::isfinite(v))
            continue;
        ++h.n;
        sum += v;
        sum2 += v * v;
        if (v < lo || v > hi) {
            ++h.outside;
            continue;
        }
        const int b = std::min(bins - 1, int((v - lo) / (hi - lo) * bins));
        ++h.counts[std::size_t(b)];
    }
    if (h.n) {
        h.mean = sum / double(h.n);
        h.stddev = std::sqrt(std::max(0.0, sum2 / double(h.n) - h.mean * h.mean));
    }
    return h;
}

QJsonObject curvatureToJson(const CurvatureResult& r)
{
    QJsonObject o;
    o["curvature_gradient"] = r.curvatureGradient;
    o["robust_gradient"] = r.robustGradient;
    o["plane_rms"] = r.planeRms;
    o["inliers"] = double(r.inliers);
    o["points"] = double(r.points);
    o["threshold"] = r.threshold;
    o["z_min"] = r.zMin;
    o["z_max"] = r.zMax;
    o["z_mean"] = r.zMean;
    o["plane"] = planeToJson(r.plane);
    return o;
}

QJsonObject histogramToJson(const Histogram& h)
{
    QJsonArray counts;
    for (auto c : h.counts)
        counts.append(double(c));
    QJsonObject o;
    o["lo"] = h.lo;
    o["hi"] = h.hi;
    o["bins"] = int(h.counts.size());
    o["counts"] = counts;
    o["n"] = double(h.n);
    o["outside"] = double(h.outside);
    o["mean"] = h.mean;
    o["std"] = h.stddev;
    return o;
}

} // namespace tofmpi
