#include "metrics/curvature.h"

#include "common/error.h"
#include "geometry/cloud.h"
#include "groundtruth/ransac.h"
#include "io/frame.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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
    check(maxRefineRounds >= 1 && maxRefineRounds <= 10000, "refinement rounds must be 1..10000");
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

namespace {

/// Equation 5 of the points `idx` of `pts` in the coordinates of `plane`, their least-squares
/// plane (normal towards the camera): z is the signed distance to it.
void measure(const PointSet& pts, const std::vector<std::uint32_t>& idx, const Plane& plane, const CurvatureParams& p,
             CurvatureResult& r)
{
    r.plane = plane;
    r.inliers = idx.size();
    std::vector<double> z(idx.size());
    double sum = 0, extent = 0;
    for (std::size_t k = 0; k < z.size(); ++k) {
        const Eigen::Vector3d q = pts.point(idx[k]);
        z[k] = plane.distance(q);
        sum += z[k];
        extent = std::max(extent, q.cwiseAbs().maxCoeff());
    }
    const double n = double(z.size());
    r.zMean = sum / n;
    r.planeRms = planeRms(pts, idx, plane); // the plane is the points' least-squares plane
    const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
    r.zMin = *mn;
    r.zMax = *mx;
    const double span = r.zMax - r.zMin;
    // A flat set (its spread within a few float steps of its coordinates): the least-squares
    // definition calls it balanced (0.5); point2plane.py sets the "above" sum to 0.1 when it
    // is 0, which gives 0.
    const double resolution = 8.0 * double(std::numeric_limits<float>::epsilon()) * extent;
    r.curvatureGradient = span > resolution ? (r.zMax - r.zMean) / span
                                   : (p.definition == CurvatureDefinition::Reference ? 0.0 : 0.5);
    std::sort(z.begin(), z.end());
    auto pct = [&](double q) {
        const double pos = q / 100.0 * (n - 1);
        const std::size_t i = std::size_t(std::floor(pos));
        const double f = pos - double(i);
        return i + 1 < z.size() ? z[i] * (1 - f) + z[i + 1] * f : z.back();
    };
    const double lo = pct(p.lowPercentile), hi = pct(p.highPercentile);
    r.robustGradient = hi - lo > resolution ? std::clamp((hi - r.zMean) / (hi - lo), 0.0, 1.0) : 0.5;
}

void requirePoints(const PointSet& pts, const CurvatureParams& p, const std::string& ctx)
{
    if (pts.size() < std::size_t(std::max(3, p.minInliers)))
        throwInputError(ctx, "has only " + std::to_string(pts.size()) + " valid points; the curvature metric needs " +
                                 std::to_string(std::max(3, p.minInliers)));
}

/// RANSAC for the largest plane, any orientation, its best hypothesis as it is.
RansacSettings largestPlaneSettings(double threshold, int iterations, double probability, std::uint64_t seed)
{
    RansacSettings rs;
    rs.threshold = threshold;
    rs.maxAngleDeg = 90;
    rs.maxIterations = iterations;
    rs.probability = probability;
    rs.seed = seed;
    rs.refineRounds = 0;
    return rs;
}

RansacOutcome largestPlaneHypothesis(const PointSet& pts, double threshold, int iterations, double probability,
                                     const CurvatureParams& p, const std::string& ctx)
{
    RansacOutcome fit = ransacPlane(pts, largestPlaneSettings(threshold, iterations, probability, p.seed));
    if (!fit.found || fit.inliers.size() < std::size_t(p.minInliers))
        throwInputError(ctx, "no plane with " + std::to_string(p.minInliers) + " points within " +
                                 std::to_string(threshold) + " found for the curvature metric");
    return fit;
}

/// Planes tried besides the first: a floor and a wall, or two walls, can be of a size.
constexpr int kOtherPlanes = 2;

struct Settled {
    std::vector<std::uint32_t> set;
    Plane plane;
    int rounds = 0;
    bool converged = false, cycled = false;
};

/// The least-squares fixed point from `set` (the inliers of `plane`): refit, reselect within
/// the threshold, until the set repeats (a cycle of sets takes its largest).
Settled settle(const PointSet& pts, Plane plane, std::vector<std::uint32_t> set, double threshold,
               const CurvatureParams& p, const std::string& ctx)
{
    Settled out;
    std::vector<std::vector<std::uint32_t>> seen; // the sets of the last rounds, for cycles
    for (out.rounds = 1; out.rounds <= p.maxRefineRounds; ++out.rounds) {
        Plane ls;
        if (!fitPlaneLeastSquares(pts, set, plane, ls))
            throwInputError(ctx, "the curvature metric's plane is degenerate");
        plane = ls.towardsCamera();
        std::vector<std::uint32_t> next = planeInliers(pts, plane, threshold);
        if (next.size() < std::size_t(p.minInliers))
            throwInputError(ctx, "the curvature metric's plane keeps only " + std::to_string(next.size()) +
                                     " points within " + std::to_string(threshold));
        if (next == set) {
            out.converged = true;
            break;
        }
        seen.push_back(set);
        if (seen.size() > 8)
            seen.erase(seen.begin());
        const auto again = std::find(seen.begin(), seen.end(), next);
        if (again != seen.end()) {
            // A cycle (sets that select each other in turn): its largest set is taken (the
            // first in index order among equals), so that the result does not depend on where
            // the cycle was entered.
            auto pick = again;
            for (auto it = again; it != seen.end(); ++it)
                if (it->size() > pick->size() || (it->size() == pick->size() && *it < *pick))
                    pick = it;
            set = *pick;
            if (!fitPlaneLeastSquares(pts, set, plane, ls))
                throwInputError(ctx, "the curvature metric's plane is degenerate");
            plane = ls.towardsCamera();
            out.converged = true;
            out.cycled = true;
            break;
        }
        set = std::move(next);
    }
    out.rounds = std::min(out.rounds, p.maxRefineRounds);
    if (!out.converged) { // the plane of the last set, as a settled one has
        Plane ls;
        if (!fitPlaneLeastSquares(pts, set, plane, ls))
            throwInputError(ctx, "the curvature metric's plane is degenerate");
        plane = ls.towardsCamera();
    }
    out.set = std::move(set);
    out.plane = plane;
    return out;
}

} // namespace

const char* curvatureDefinitionName(CurvatureDefinition d)
{
    return d == CurvatureDefinition::Reference ? "reference" : "least-squares";
}

const char* metricRegionName(MetricRegion r)
{
    return r == MetricRegion::Floor ? "floor" : "largest-plane";
}

CurvatureDefinition parseCurvatureDefinition(const std::string& s)
{
    if (s == "least-squares")
        return CurvatureDefinition::LeastSquares;
    if (s == "reference")
        return CurvatureDefinition::Reference;
    throwUsageError("--metric must be least-squares or reference, not '" + s + "'");
}

MetricRegion parseMetricRegion(const std::string& s)
{
    if (s == "floor")
        return MetricRegion::Floor;
    if (s == "largest-plane")
        return MetricRegion::LargestPlane;
    throwUsageError("--region must be floor or largest-plane, not '" + s + "'");
}

void setMetricOptions(CurvatureParams& p, const std::string& metric, const std::string& region, bool regionGiven,
                      const std::string& command)
{
    p.definition = parseCurvatureDefinition(metric);
    p.region = parseMetricRegion(region);
    if (p.definition != CurvatureDefinition::Reference)
        return;
    if (regionGiven && p.region == MetricRegion::Floor)
        throwUsageError(command + ": --metric reference measures the largest plane, as point2plane.py; --region floor "
                                  "does not apply");
    p.region = MetricRegion::LargestPlane;
}

CurvatureResult curvatureGradient(const PointSet& pts, const CurvatureParams& p, const std::string& ctx,
                                  std::vector<std::uint32_t>* inliers)
{
    p.validate();
    requirePoints(pts, p, ctx);
    CurvatureResult r;
    r.points = pts.size();
    r.region = MetricRegion::LargestPlane;
    r.definition = p.definition;
    if (p.definition == CurvatureDefinition::Reference) {
        // point2plane.py: the cloud divided by the largest coordinate of its third point (the
        // reference's bug: it meant the z maximum), Open3D's segment_plane at 0.175 with 100
        // iterations, whose plane is the least-squares plane of the best hypothesis' inliers.
        const double scale = pts.point(2).maxCoeff();
        if (!(scale > 0))
            throwInputError(ctx, "the reference metric divides the cloud by the largest coordinate of its third "
                                 "point, which is " + std::to_string(scale) + " here");
        r.threshold = kReferenceThreshold * scale;
        const RansacOutcome fit = largestPlaneHypothesis(pts, r.threshold, kReferenceIterations, 0.99999999, p, ctx);
        Plane ls;
        if (!fitPlaneLeastSquares(pts, fit.inliers, fit.plane.towardsCamera(), ls))
            throwInputError(ctx, "the curvature metric's plane is degenerate");
        r.rounds = 1;
        r.converged = true;
        measure(pts, fit.inliers, ls.towardsCamera(), p, r);
        if (inliers)
            *inliers = fit.inliers;
        return r;
    }
    if (p.thresholdM > 0) {
        r.threshold = p.thresholdM;
    } else {
        std::vector<float> z(pts.z.begin(), pts.z.end());
        std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
        r.threshold = p.thresholdRelative * double(z[z.size() / 2]);
    }
    // The support from RANSAC; then the plane is the least-squares (orthogonal regression)
    // plane of its own inliers: refit, reselect within the threshold, until the set repeats.
    // Planes of similar size (a floor and a wall) are both settled: RANSAC is run again on the
    // points the settled planes leave, and the largest fixed point is the metric's plane, so
    // that which of them a seed's draws meet first does not matter.
    const RansacOutcome fit = largestPlaneHypothesis(pts, r.threshold, p.maxIterations, p.probability, p, ctx);
    Settled best = settle(pts, fit.plane.towardsCamera(), fit.inliers, r.threshold, p, ctx);
    std::vector<std::uint8_t> taken(pts.size(), 0);
    for (const std::uint32_t i : best.set)
        taken[i] = 1;
    for (int k = 1; k <= kOtherPlanes; ++k) {
        std::vector<std::uint32_t> rest;
        for (std::size_t i = 0; i < pts.size(); ++i)
            if (!taken[i])
                rest.push_back(std::uint32_t(i));
        if (rest.size() < std::max(std::size_t(p.minInliers), best.set.size() / 2))
            break;
        const RansacOutcome other = ransacPlane(
            pts.subset(rest), largestPlaneSettings(r.threshold, p.maxIterations, p.probability, p.seed + std::uint64_t(k)));
        if (!other.found || other.inliers.size() < best.set.size() / 2)
            break;
        // Another plane that cannot be settled (degenerate, or it thins out) is no candidate.
        std::optional<Settled> cand;
        try {
            cand = settle(pts, other.plane.towardsCamera(), planeInliers(pts, other.plane, r.threshold), r.threshold, p, ctx);
        } catch (const Error& e) {
            if (e.code() != ErrorCode::InvalidInput)
                throw;
            break;
        }
        for (const std::uint32_t i : cand->set)
            taken[i] = 1;
        if (cand->set.size() > best.set.size() || (cand->set.size() == best.set.size() && cand->set < best.set))
            best = std::move(*cand);
    }
    r.rounds = best.rounds;
    r.converged = best.converged;
    r.cycled = best.cycled;
    measure(pts, best.set, best.plane, p, r);
    if (inliers)
        *inliers = std::move(best.set);
    return r;
}

CurvatureResult curvatureGradientOfRegion(const PointSet& pts, const std::vector<std::uint32_t>& region,
                                          const CurvatureParams& p, const std::string& ctx)
{
    p.validate();
    CurvatureResult r;
    r.points = pts.size();
    r.region = MetricRegion::Floor;
    r.definition = CurvatureDefinition::LeastSquares;
    if (region.size() < std::size_t(std::max(3, p.minInliers)))
        throwInputError(ctx, "the metric's region holds only " + std::to_string(region.size()) +
                                 " valid pixels; at least " + std::to_string(std::max(3, p.minInliers)) + " are needed");
    Plane like;
    like.normal = Eigen::Vector3d(0, 0, -1);
    Plane ls;
    if (!fitPlaneLeastSquares(pts, region, like, ls))
        throwInputError(ctx, "the metric's region is not a surface (its least-squares plane is degenerate)");
    r.rounds = 1;
    r.converged = true;
    measure(pts, region, ls.towardsCamera(), p, r);
    return r;
}

std::vector<CurvatureResult> curvatureGradients(const std::vector<const PointSet*>& clouds, const cv::Mat& floorMask,
                                                const CurvatureParams& p, const std::vector<std::string>& contexts)
{
    p.validate();
    if (contexts.size() != clouds.size())
        throwUsageError("curvatureGradients: one context per cloud");
    std::vector<CurvatureResult> out;
    if (p.region == MetricRegion::LargestPlane || p.definition == CurvatureDefinition::Reference) {
        for (std::size_t k = 0; k < clouds.size(); ++k)
            out.push_back(curvatureGradient(*clouds[k], p, contexts[k]));
        return out;
    }
    if (clouds.empty())
        return out;
    // The floor region: the pixels of the mask valid in every cloud.
    const int w = clouds.front()->width, h = clouds.front()->height;
    if (floorMask.type() != CV_8UC1 || floorMask.cols != w || floorMask.rows != h)
        throwUsageError("curvatureGradients: the floor mask must be an 8-bit image of the clouds' size");
    std::vector<std::uint8_t> count(floorMask.total(), 0);
    for (const PointSet* c : clouds) {
        if (c->width != w || c->height != h)
            throwUsageError("curvatureGradients: the clouds must have one size");
        for (std::size_t i = 0; i < c->size(); ++i)
            ++count[c->pixel[i]];
    }
    const std::uint8_t* m = floorMask.ptr<std::uint8_t>(0);
    const std::uint8_t all = std::uint8_t(clouds.size());
    for (std::size_t k = 0; k < clouds.size(); ++k) {
        const PointSet& c = *clouds[k];
        std::vector<std::uint32_t> region;
        for (std::size_t i = 0; i < c.size(); ++i)
            if (m[c.pixel[i]] && count[c.pixel[i]] == all)
                region.push_back(std::uint32_t(i));
        out.push_back(curvatureGradientOfRegion(c, region, p, contexts[k]));
    }
    return out;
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
    o["region"] = metricRegionName(r.region);
    o["definition"] = curvatureDefinitionName(r.definition);
    o["rounds"] = r.rounds;
    o["converged"] = r.converged;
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
