#include "groundtruth/physical_scene.h"

#include "geometry/cloud.h"
#include "groundtruth/ransac.h"
#include "groundtruth/robust.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace tofmpi {

PixelRays pixelRays(const RayTable& rays)
{
    const int w = rays.width(), h = rays.height();
    const std::vector<float>& X = rays.x();
    const std::vector<float>& Y = rays.y();
    const std::vector<float>& S = rays.s();
    PixelRays out;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    out.dir.resize(n);
    out.omega.resize(n);
    out.rangePerDepth.resize(n);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const std::size_t i = std::size_t(v) * std::size_t(w) + std::size_t(u);
            const double x = X[i], y = Y[i], q = std::sqrt(1 + x * x + y * y);
            out.dir[i] = Eigen::Vector3f(float(x / q), float(y / q), float(1 / q));
            out.rangePerDepth[i] = float(double(S[i]) * q);
            // The pixel's solid angle: the Jacobian of its normalized coordinates over
            // (1 + x^2 + y^2)^(3/2), with differences to its neighbours.
            const int ul = std::max(0, u - 1), ur = std::min(w - 1, u + 1);
            const int vt = std::max(0, v - 1), vb = std::min(h - 1, v + 1);
            const std::size_t l = std::size_t(v) * std::size_t(w) + std::size_t(ul);
            const std::size_t r = std::size_t(v) * std::size_t(w) + std::size_t(ur);
            const std::size_t t = std::size_t(vt) * std::size_t(w) + std::size_t(u);
            const std::size_t b = std::size_t(vb) * std::size_t(w) + std::size_t(u);
            const double du = ur > ul ? 1.0 / (ur - ul) : 0, dv = vb > vt ? 1.0 / (vb - vt) : 0;
            const double xu = (X[r] - X[l]) * du, yu = (Y[r] - Y[l]) * du;
            const double xv = (X[b] - X[t]) * dv, yv = (Y[b] - Y[t]) * dv;
            out.omega[i] = float(std::abs(xu * yv - xv * yu) / (q * q * q));
        }
    return out;
}

BinGrid makeBins(const Frame& frame, const PixelRays& rays, int targetWidth)
{
    const int w = frame.width(), h = frame.height();
    BinGrid g;
    g.f = std::max(1, int(std::lround(double(w) / std::max(1, targetWidth))));
    g.width = (w + g.f - 1) / g.f;
    g.height = (h + g.f - 1) / g.f;
    const std::size_t n = std::size_t(g.width) * std::size_t(g.height);
    g.dir.assign(n, Eigen::Vector3f::Zero());
    g.omega.assign(n, 0.f);
    g.range.assign(n, 0.f);
    g.ab.assign(n, 0.f);
    const bool hasAb = !frame.ab.empty() && frame.ab.size() == frame.depth.size() && frame.ab.type() == CV_16UC1;
    double saturation = 0;
    if (hasAb) {
        double lo = 0, hi = 0;
        cv::minMaxLoc(frame.ab, &lo, &hi);
        saturation = 0.98 * hi;
    }
    std::vector<float> ranges;
    for (int bv = 0; bv < g.height; ++bv)
        for (int bu = 0; bu < g.width; ++bu) {
            const std::size_t b = std::size_t(bv) * std::size_t(g.width) + std::size_t(bu);
            Eigen::Vector3d d(0, 0, 0);
            double omega = 0, abSum = 0;
            int abCount = 0;
            ranges.clear();
            for (int v = bv * g.f; v < std::min(h, (bv + 1) * g.f); ++v)
                for (int u = bu * g.f; u < std::min(w, (bu + 1) * g.f); ++u) {
                    const std::size_t i = std::size_t(v) * std::size_t(w) + std::size_t(u);
                    d += rays.dir[i].cast<double>();
                    omega += rays.omega[i];
                    const float depth = frame.depth.at<float>(v, u);
                    if (!(depth > 0))
                        continue;
                    ranges.push_back(depth * 1e-3f * rays.rangePerDepth[i]);
                    if (hasAb) {
                        const double a = frame.ab.at<std::uint16_t>(v, u);
                        if (a > 0 && a < saturation) {
                            abSum += a;
                            ++abCount;
                        }
                    }
                }
            g.dir[b] = d.normalized().cast<float>();
            g.omega[b] = float(omega);
            if (!ranges.empty()) {
                std::nth_element(ranges.begin(), ranges.begin() + long(ranges.size() / 2), ranges.end());
                g.range[b] = ranges[ranges.size() / 2];
                g.ab[b] = abCount * 2 > int(ranges.size()) ? float(abSum / abCount) : 0.f;
            }
        }
    return g;
}

namespace {

/// Least-squares plane of the points listed, oriented towards the camera; false if degenerate.
bool fitPoints(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint32_t>& idx, Plane& out)
{
    Moments m;
    for (const std::uint32_t i : idx)
        m.add(points[i].x(), points[i].y(), points[i].z());
    Plane fitted;
    if (!m.plane(out, fitted))
        return false;
    out = fitted.towardsCamera();
    return true;
}

} // namespace

std::vector<Plane> findPlanes(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint8_t>& valid,
                              int width, int height, double tau, std::size_t minSupport, int maxPlanes,
                              std::uint64_t seed, std::vector<int>& support)
{
    support.assign(points.size(), -1);
    std::vector<Plane> planes;
    std::vector<std::vector<std::uint32_t>> members;
    for (int k = 0; k < std::min(maxPlanes, 32); ++k) {
        PointSet rest;
        rest.width = width;
        rest.height = height;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (valid[i] && support[i] < 0) {
                rest.x.push_back(points[i].x());
                rest.y.push_back(points[i].y());
                rest.z.push_back(points[i].z());
                rest.pixel.push_back(std::uint32_t(i));
            }
        if (rest.size() < std::max<std::size_t>(3, minSupport))
            break;
        RansacSettings rs;
        rs.threshold = tau;
        rs.maxAngleDeg = 90;
        rs.maxIterations = 500;
        rs.seed = seed + std::uint64_t(k) * 7919;
        rs.refineRounds = 1;
        const RansacOutcome o = ransacPlane(rest, rs);
        if (!o.found || o.inliers.size() < minSupport)
            break;
        std::vector<std::uint32_t> mine;
        for (const std::uint32_t j : o.inliers) {
            const std::uint32_t i = rest.pixel[j];
            support[i] = int(planes.size());
            mine.push_back(i);
        }
        planes.push_back(o.plane.towardsCamera());
        members.push_back(std::move(mine));
    }
    // Nearly coplanar planes (a surface split by the threshold, a floor seen on both sides of a
    // box) are one: merged into the first, refitted.
    for (std::size_t a = 0; a < planes.size(); ++a)
        for (std::size_t b = a + 1; b < planes.size();) {
            double mean = 0;
            for (const std::uint32_t i : members[b])
                mean += std::abs(planes[a].distance(points[i].cast<double>()));
            mean /= double(std::max<std::size_t>(1, members[b].size()));
            if (Plane::angleBetweenDeg(planes[a], planes[b]) < 5 && mean < tau) {
                members[a].insert(members[a].end(), members[b].begin(), members[b].end());
                fitPoints(points, members[a], planes[a]);
                planes.erase(planes.begin() + long(b));
                members.erase(members.begin() + long(b));
            } else {
                ++b;
            }
        }
    support.assign(points.size(), -1);
    for (std::size_t k = 0; k < planes.size(); ++k) {
        fitPoints(points, members[k], planes[k]);
        for (const std::uint32_t i : members[k])
            support[i] = int(k);
    }
    return planes;
}

std::vector<std::uint32_t> planesNear(const std::vector<int>& labels, int width, int height, int reach)
{
    std::vector<std::uint32_t> bits(labels.size(), 0), across(labels.size(), 0);
    for (std::size_t i = 0; i < labels.size(); ++i)
        bits[i] = labels[i] >= 0 && labels[i] < 32 ? (1u << labels[i]) : 0u;
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u) {
            std::uint32_t m = 0;
            for (int x = std::max(0, u - reach); x <= std::min(width - 1, u + reach); ++x)
                m |= bits[std::size_t(v) * std::size_t(width) + std::size_t(x)];
            across[std::size_t(v) * std::size_t(width) + std::size_t(u)] = m;
        }
    for (int v = 0; v < height; ++v)
        for (int u = 0; u < width; ++u) {
            std::uint32_t m = 0;
            for (int y = std::max(0, v - reach); y <= std::min(height - 1, v + reach); ++y)
                m |= across[std::size_t(y) * std::size_t(width) + std::size_t(u)];
            bits[std::size_t(v) * std::size_t(width) + std::size_t(u)] = m;
        }
    return bits;
}

std::vector<int> assignBins(const BinGrid& bins, const std::vector<float>& corrected, const std::vector<Plane>& planes,
                            const std::vector<int>& support, int reach, double below, double above)
{
    const std::vector<std::uint32_t> near = planesNear(support, bins.width, bins.height, reach);
    std::vector<int> label(bins.size(), -1);
    auto fits = [&](std::size_t b, std::size_t k, double& e) {
        const double t = rayToPlane(bins.dir[b], planes[k]);
        e = double(corrected[b]) - t;
        return t > 0 && e >= -below && e <= above;
    };
    std::vector<std::uint32_t> queue;
    for (std::size_t b = 0; b < bins.size(); ++b) {
        if (!(corrected[b] > 0))
            continue;
        double best = 1e30;
        for (std::size_t k = 0; k < planes.size() && k < 32; ++k) {
            double e = 0;
            if ((near[b] & (1u << k)) && fits(b, k, e) && std::abs(e) < best) {
                best = std::abs(e);
                label[b] = int(k);
            }
        }
        if (label[b] >= 0)
            queue.push_back(std::uint32_t(b));
    }
    // Grown breadth first: a bin takes the surface of the first labelled neighbour it fits.
    const int w = bins.width, h = bins.height;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const std::uint32_t b = queue[q];
        const int u = int(b % std::uint32_t(w)), v = int(b / std::uint32_t(w));
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int c = 0; c < 4; ++c) {
            const int x = u + du[c], y = v + dv[c];
            if (x < 0 || y < 0 || x >= w || y >= h)
                continue;
            const std::size_t n = std::size_t(y) * std::size_t(w) + std::size_t(x);
            double e = 0;
            if (label[n] < 0 && corrected[n] > 0 && fits(n, std::size_t(label[b]), e)) {
                label[n] = label[b];
                queue.push_back(std::uint32_t(n));
            }
        }
    }
    return label;
}

} // namespace tofmpi
