// See scene_score.h.

#include "support/scene_score.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tofmpi::test {

Eigen::Vector3d pointOf(const SceneFrame& s, const cv::Mat& depth, int i)
{
    const int u = i % depth.cols, v = i / depth.cols;
    const auto& K = s.camera.K;
    Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
    const double range = depth.at<float>(i) * 1e-3;
    return s.camera.depthKind == DepthKind::Radial ? Eigen::Vector3d(ray.normalized() * range)
                                                   : Eigen::Vector3d(ray * range);
}

double heightAboveFloor(const SceneFrame& s, int i)
{
    return s.floorNormal.dot(pointOf(s, s.trueDepth, i)) + s.floorD;
}

Score score(const GroundTruthResult& r, const SceneFrame& s, double noiseRelative)
{
    double e2 = 0, r2 = 0;
    std::size_t floor = 0, done = 0, other = 0, otherChanged = 0, desk = 0, deskChanged = 0;
    for (int i = 0; i < int(s.depth.total()); ++i) {
        const int lab = s.labels.at<std::uint16_t>(i);
        const float raw = s.depth.at<float>(i);
        if (!(raw > 0))
            continue;
        const bool changed = r.changed.at<std::uint8_t>(i) != 0;
        if (lab == SceneFloor) {
            ++floor;
            const std::uint16_t g = r.depth.at<std::uint16_t>(i);
            if (r.floorMask.at<std::uint8_t>(i) && g) {
                ++done;
                const double t = s.trueDepth.at<float>(i);
                e2 += (g - t) * (g - t);
                r2 += (raw - t) * (raw - t);
            }
        } else if (lab != SceneNone) {
            const double height = heightAboveFloor(s, i);
            if (height <= noiseRelative * pointOf(s, s.trueDepth, i).norm())
                continue;
            ++other;
            otherChanged += changed;
            // The desk: what stands more than 2 cm above the floor. The feet of its legs lie
            // within the floor's noise and multipath, as the walls' first rows do, and count
            // among the other surfaces (above), not as the desk's plane being chosen.
            if (lab == SceneDesk && height > 0.02) {
                ++desk;
                deskChanged += changed;
            }
        }
    }
    Score sc;
    sc.gtRms = done ? std::sqrt(e2 / double(done)) : 1e9;
    sc.rawRms = done ? std::sqrt(r2 / double(done)) : 0;
    sc.covered = floor ? double(done) / double(floor) : 0;
    sc.otherChanged = other ? double(otherChanged) / double(other) : 0;
    sc.deskChanged = desk ? double(deskChanged) / double(desk) : 0;
    return sc;
}

double bestPlanarFloorRms(const SceneParams& sp, const GroundTruthResult& r, const SceneFrame& s)
{
    SceneParams clean = sp;
    clean.noiseRelative = 0;
    clean.holeFraction = 0;
    const SceneFrame c = renderScene(clean);
    const int w = c.depth.cols, h = c.depth.rows, win = std::max(5, w / 25);
    double least = -std::numeric_limits<double>::infinity(); // the least displaced window's mean height (m)
    for (int y0 = 0; y0 + win <= h; y0 += win / 2)
        for (int x0 = 0; x0 + win <= w; x0 += win / 2) {
            double sum = 0;
            int n = 0;
            for (int y = y0; y < y0 + win; ++y)
                for (int x = x0; x < x0 + win; ++x) {
                    const int i = y * w + x;
                    if (c.labels.at<std::uint16_t>(i) != SceneFloor || !(c.depth.at<float>(i) > 0))
                        continue;
                    sum += s.floorNormal.dot(pointOf(c, c.depth, i)) + s.floorD;
                    ++n;
                }
            if (2 * n >= win * win)
                least = std::max(least, sum / n);
        }
    if (!std::isfinite(least))
        return std::numeric_limits<double>::quiet_NaN(); // no window of floor: nothing to compare with
    // The plane n . p + floorD - least = 0 (lowered by the least displacement), met by each ray.
    const auto& K = s.camera.K;
    double e2 = 0;
    std::size_t done = 0;
    for (int i = 0; i < int(s.depth.total()); ++i) {
        if (s.labels.at<std::uint16_t>(i) != SceneFloor || !(s.depth.at<float>(i) > 0) ||
            !r.floorMask.at<std::uint8_t>(i) || !r.depth.at<std::uint16_t>(i))
            continue;
        const Eigen::Vector3d ray((i % w - K.cx) / K.fx, (i / w - K.cy) / K.fy, 1.0);
        const double t = -(s.floorD - least) / s.floorNormal.dot(ray); // z of the ray's point
        const double depth = (s.camera.depthKind == DepthKind::Radial ? t * ray.norm() : t) * 1e3;
        const double e = depth - s.trueDepth.at<float>(i);
        e2 += e * e;
        ++done;
    }
    return done ? std::sqrt(e2 / double(done)) : 0;
}

} // namespace tofmpi::test
