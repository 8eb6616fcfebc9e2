#include "synth/physical.h"

#include "common/error.h"
#include "synth/raycast.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace tofmpi {

namespace {

constexpr double kLightMPerNs = 0.299792458;

/// Lit patches, structure of arrays.
struct Patches {
    std::vector<float> x, y, z, nx, ny, nz;
    std::vector<float> weight;  ///< (albedo / pi) * solid angle
    std::vector<float> toSource; ///< |y - camera|
    std::vector<float> near2;   ///< squared distance below which the patch is summed by pixel
    std::vector<std::uint16_t> surface;
    std::vector<std::uint32_t> first, count; ///< its pixels in `pixels`
    std::vector<std::uint32_t> pixels;
    std::size_t size() const { return x.size(); }
};

Patches makePatches(const SurfaceHits& h, const Eigen::Vector3d& cam, int step)
{
    Patches P;
    for (int by = 0; by < h.height; by += step)
        for (int bx = 0; bx < h.width; bx += step) {
            std::map<std::uint16_t, std::vector<std::uint32_t>> groups;
            for (int v = by; v < std::min(h.height, by + step); ++v)
                for (int u = bx; u < std::min(h.width, bx + step); ++u) {
                    const std::uint32_t i = std::uint32_t(v * h.width + u);
                    if (h.solidAngle[i] > 0)
                        groups[h.surface[i]].push_back(i);
                }
            for (const auto& [surface, list] : groups) {
                Eigen::Vector3d c(0, 0, 0);
                double omega = 0, albedo = 0;
                for (const std::uint32_t i : list) {
                    c += h.point[i].cast<double>();
                    omega += h.solidAngle[i];
                    albedo += h.albedo[i] * h.solidAngle[i];
                }
                c /= double(list.size());
                albedo /= omega;
                const Eigen::Vector3d n = h.normal[list.front()].cast<double>();
                const double r = (c - cam).norm();
                const double cosCam = std::max(0.05, std::abs(n.dot(cam - c)) / r);
                const double size = std::sqrt(omega / cosCam) * r; // the patch's side, metres
                P.x.push_back(float(c.x()));
                P.y.push_back(float(c.y()));
                P.z.push_back(float(c.z()));
                P.nx.push_back(float(n.x()));
                P.ny.push_back(float(n.y()));
                P.nz.push_back(float(n.z()));
                P.weight.push_back(float(albedo / M_PI * omega));
                P.toSource.push_back(float(r));
                P.near2.push_back(float(4 * size * size));
                P.surface.push_back(surface);
                P.first.push_back(std::uint32_t(P.pixels.size()));
                P.count.push_back(std::uint32_t(list.size()));
                P.pixels.insert(P.pixels.end(), list.begin(), list.end());
            }
        }
    return P;
}

/// A box in float, as the segments are.
struct BoxF {
    Eigen::Vector3f lo, hi;
};

/// Whether the segment a -> a + d enters a box strictly between its ends.
bool occluded(const Eigen::Vector3f& a, const Eigen::Vector3f& d, const std::vector<BoxF>& boxes)
{
    int axis = -1;
    const Eigen::Vector3f e = a + d, lo = a.cwiseMin(e), hi = a.cwiseMax(e);
    for (const BoxF& b : boxes) {
        if ((hi.array() < b.lo.array()).any() || (lo.array() > b.hi.array()).any())
            continue; // the segment's bounds miss the box

        const float t = rayBoxEntry(b.lo, b.hi, a, d, axis);
        if (t > 0 && t < 1 - 1e-4f)
            return true;
    }
    return false;
}

/// Indirect sums at a surface point: energy and energy times the path beyond x (|y| + |x - y|),
/// of all returns and of those in the first and the second gate (judged with the point's
/// range). The gates' charges are linear in the point's range given these, so that they can be
/// interpolated between points of one surface.
struct Indirect {
    double e = 0, el = 0, e1 = 0, l1 = 0, e2 = 0, l2 = 0;
    void add(const Indirect& o, double w)
    {
        e += w * o.e, el += w * o.el, e1 += w * o.e1, l1 += w * o.l1, e2 += w * o.e2, l2 += w * o.l2;
    }
    void scale(double w)
    {
        e *= w, el *= w, e1 *= w, l1 *= w, e2 *= w, l2 *= w;
    }
};

/// Gate charges of a return of energy e over path length l, with the window of path length T
/// (T <= 0: ideal, not used).
inline void gates(double e, double l, double T, double& q1, double& q2)
{
    if (l <= T) {
        q1 += e * (T - l);
        q2 += e * l;
    } else if (l < 2 * T) {
        q2 += e * (2 * T - l);
    }
}

/// The one-bounce sums at the point of `pixel`; `range` holds every pixel's distance to the camera.
Indirect indirectAt(const SurfaceHits& h, const Patches& P, const std::vector<float>& range, std::uint32_t pixel,
                    const std::vector<BoxF>& boxes, double window)
{
    const double xRange = range[pixel];
    Indirect out;
    const Eigen::Vector3f x = h.point[pixel], n = h.normal[pixel];
    const std::uint16_t own = h.surface[pixel];
    auto add = [&](const Eigen::Vector3f& d, float d2, float cx, float cy, double weight, double toSource) {
        if (!boxes.empty() && occluded(x, d, boxes))
            return;
        const double e = weight * double(cx) * double(cy) / (double(d2) * double(d2));
        const double beyond = toSource + std::sqrt(double(d2));
        out.e += e;
        out.el += e * beyond;
        if (window > 0 && beyond + xRange <= window) {
            out.e1 += e;
            out.l1 += e * beyond;
        } else if (window > 0 && beyond + xRange < 2 * window) {
            out.e2 += e;
            out.l2 += e * beyond;
        }
    };
    for (std::size_t k = 0; k < P.size(); ++k) {
        if (P.surface[k] == own)
            continue; // one plane: no bounce between its points
        const Eigen::Vector3f d(P.x[k] - x.x(), P.y[k] - x.y(), P.z[k] - x.z());
        const float cx = n.dot(d), cy = -(P.nx[k] * d.x() + P.ny[k] * d.y() + P.nz[k] * d.z());
        const float d2 = d.squaredNorm();
        if (d2 >= P.near2[k]) {
            if (cx > 0 && cy > 0)
                add(d, d2, cx, cy, P.weight[k], P.toSource[k]);
            continue;
        }
        // Near: the patch's pixels one by one (corners, where 1/d^2 varies across the patch).
        for (std::uint32_t j = P.first[k]; j < P.first[k] + P.count[k]; ++j) {
            const std::uint32_t i = P.pixels[j];
            const Eigen::Vector3f dj = h.point[i] - x;
            const float cxj = n.dot(dj), cyj = -h.normal[i].dot(dj);
            if (cxj <= 0 || cyj <= 0)
                continue;
            const float d2j = dj.squaredNorm();
            if (!(d2j > 0))
                continue;
            add(dj, d2j, cxj, cyj, double(h.albedo[i]) / M_PI * double(h.solidAngle[i]), range[i]);
        }
    }
    return out;
}

} // namespace

void SurfaceHits::allocate(int w, int h)
{
    width = w;
    height = h;
    const std::size_t n = std::size_t(std::max(0, w)) * std::size_t(std::max(0, h));
    point.assign(n, Eigen::Vector3f::Zero());
    normal.assign(n, Eigen::Vector3f::Zero());
    albedo.assign(n, 0.f);
    solidAngle.assign(n, 0.f);
    surface.assign(n, 0);
}

void PhysicalMpiParams::validate() const
{
    auto require = [](bool ok, const char* what) {
        if (!ok)
            throwUsageError(std::string("synth: ") + what);
    };
    for (const double a : {floorAlbedo, wallAlbedo, ceilingAlbedo, boxAlbedo})
        require(std::isfinite(a) && a > 0 && a <= 1, "albedos must be in (0, 1]");
    require(std::isfinite(albedoJitter) && albedoJitter >= 0 && albedoJitter < 0.5, "albedo jitter must be 0..0.5");
    require(std::isfinite(pulseNs) && pulseNs >= 0 && pulseNs <= 10000, "pulse width must be 0..10000 ns");
    require(patchStep >= 1 && patchStep <= 64, "patch step must be 1..64");
    require(receiverStep >= 1 && receiverStep <= 64, "receiver step must be 1..64");
    require(std::isfinite(noiseAtOneMetreM) && noiseAtOneMetreM >= 0 && noiseAtOneMetreM < 1,
            "noise at 1 m must be 0..1 m");
    require(std::isfinite(minSignal) && minSignal >= 0 && minSignal < 1, "minimum signal must be 0..1");
}

} // namespace tofmpi

namespace tofmpi {

PhysicalReturn simulatePhysicalReturn(const SurfaceHits& h, const Eigen::Vector3d& cam,
                                      const std::vector<SynthBox>& boxes, const PhysicalMpiParams& p)
{
    p.validate();
    const int w = h.width, ht = h.height;
    if (w < 2 || ht < 2 || h.point.size() != std::size_t(w) * std::size_t(ht) || h.normal.size() != h.point.size() ||
        h.albedo.size() != h.point.size() || h.solidAngle.size() != h.point.size() || h.surface.size() != h.point.size())
        throwUsageError("synth: the surface hits must be at least 2 x 2 and match their size");
    const Patches P = makePatches(h, cam, p.patchStep);
    const double window = p.pulseNs > 0 ? kLightMPerNs * p.pulseNs : 0.0; // T as a path length
    const int step = p.receiverStep;
    std::vector<int> gu, gv;
    for (int u = 0; u < w; u += step)
        gu.push_back(u);
    if (gu.back() != w - 1)
        gu.push_back(w - 1);
    for (int v = 0; v < ht; v += step)
        gv.push_back(v);
    if (gv.back() != ht - 1)
        gv.push_back(ht - 1);
    const Eigen::Vector3f camF = cam.cast<float>();
    std::vector<BoxF> boxesF;
    for (const SynthBox& b : boxes)
        boxesF.push_back({b.lo.cast<float>(), b.hi.cast<float>()});
    std::vector<float> range(h.point.size());
    for (std::size_t i = 0; i < range.size(); ++i)
        range[i] = (h.point[i] - camF).norm();

    // 1. The indirect sums at the receivers.
    std::vector<Indirect> R(gu.size() * gv.size());
    cv::parallel_for_(cv::Range(0, int(gv.size())), [&](const cv::Range& rows) {
        for (int j = rows.start; j < rows.end; ++j)
            for (std::size_t k = 0; k < gu.size(); ++k) {
                const std::uint32_t i = std::uint32_t(gv[std::size_t(j)] * w + gu[k]);
                if (h.solidAngle[i] > 0)
                    R[std::size_t(j) * gu.size() + k] = indirectAt(h, P, range, i, boxesF, window);
            }
    });
    // The receivers' cell of every column and row: grid[k] <= position <= grid[k + 1].
    auto cellsOf = [](const std::vector<int>& grid, int n) {
        std::vector<int> cell(static_cast<std::size_t>(n));
        for (int x = 0, k = 0; x < n; ++x) {
            while (k + 2 < int(grid.size()) && grid[std::size_t(k + 1)] <= x)
                ++k;
            cell[std::size_t(x)] = k;
        }
        return cell;
    };
    const std::vector<int> cellU = cellsOf(gu, w), cellV = cellsOf(gv, ht);

    // Pixels within two receiver steps of another surface: there (corners) the bias bends
    // faster than the receivers can follow, and they are summed exactly.
    cv::Mat edge = cv::Mat::zeros(ht, w, CV_8UC1);
    for (int v = 0; v < ht; ++v)
        for (int u = 0; u < w; ++u) {
            const std::uint16_t here = h.surface[std::size_t(v * w + u)];
            if ((u + 1 < w && h.surface[std::size_t(v * w + u + 1)] != here) ||
                (v + 1 < ht && h.surface[std::size_t((v + 1) * w + u)] != here)) {
                edge.at<std::uint8_t>(v, u) = 255;
                if (u + 1 < w)
                    edge.at<std::uint8_t>(v, u + 1) = 255;
                if (v + 1 < ht)
                    edge.at<std::uint8_t>(v + 1, u) = 255;
            }
        }
    cv::Mat nearEdge;
    const int reach = 2 * step;
    cv::dilate(edge, nearEdge, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * reach + 1, 2 * reach + 1)));

    // 2. Every pixel: the direct return, the interpolated indirect sums of its own surface (or
    //    its exact sums), and the gates.
    PhysicalReturn out;
    out.rangeM = cv::Mat::zeros(ht, w, CV_32FC1);
    out.energy = cv::Mat::zeros(ht, w, CV_32FC1);
    out.indirect = cv::Mat::zeros(ht, w, CV_32FC1);
    cv::parallel_for_(cv::Range(0, ht), [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v)
            for (int u = 0; u < w; ++u) {
                const std::uint32_t i = std::uint32_t(v * w + u);
                if (!(h.solidAngle[i] > 0))
                    continue;
                const double r = range[i];
                const double cosx = double(h.normal[i].dot(camF - h.point[i])) / r;
                if (!(cosx > 0))
                    continue; // a surface seen from behind returns nothing
                const double direct = cosx / (r * r);
                const int ku = cellU[std::size_t(u)], kv = cellV[std::size_t(v)];
                const double fu = double(u - gu[std::size_t(ku)]) / double(gu[std::size_t(ku + 1)] - gu[std::size_t(ku)]);
                const double fv = double(v - gv[std::size_t(kv)]) / double(gv[std::size_t(kv + 1)] - gv[std::size_t(kv)]);
                // Interpolated where the receivers around are all of the pixel's surface; next to
                // another surface (where the bias changes fastest: corners) summed exactly.
                Indirect I;
                bool inside = step == 1 || nearEdge.at<std::uint8_t>(v, u) == 0;
                for (int c = 0; c < 4 && inside; ++c) {
                    const int a = ku + (c & 1), b = kv + (c >> 1);
                    const double wc = ((c & 1) ? fu : 1 - fu) * ((c >> 1) ? fv : 1 - fv);
                    if (wc <= 0)
                        continue;
                    const std::uint32_t pc = std::uint32_t(gv[std::size_t(b)] * w + gu[std::size_t(a)]);
                    inside = h.surface[pc] == h.surface[i] && h.solidAngle[pc] > 0;
                    if (inside)
                        I.add(R[std::size_t(b) * gu.size() + std::size_t(a)], wc);
                }
                if (!inside) {
                    I = indirectAt(h, P, range, i, boxesF, window);
                }
                double path = 0;
                if (window > 0) {
                    // Gate 1 holds e (T - l) and gate 2 e l of a return of path l <= T; gate 2
                    // holds e (2T - l) of one with T < l < 2T.
                    double q1 = I.e1 * (window - r) - I.l1, q2 = I.l1 + I.e1 * r + I.e2 * (2 * window - r) - I.l2;
                    gates(direct, 2 * r, window, q1, q2);
                    path = q1 + q2 > 0 ? window * q2 / (q1 + q2) : 0.0;
                } else {
                    path = (direct * 2 * r + I.el + I.e * r) / (direct + I.e);
                }
                out.rangeM.at<float>(v, u) = float(path / 2);
                out.energy.at<float>(v, u) = float(double(h.albedo[i]) * (direct + I.e));
                out.indirect.at<float>(v, u) = float(I.e / direct);
            }
    });
    return out;
}

} // namespace tofmpi
