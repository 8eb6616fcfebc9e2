#include "groundtruth/floor_axis.h"

#include "groundtruth/robust.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

namespace tofmpi {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr std::uint32_t kSkip = 0xffffffffu;

// Search ranges: the supported rig range with a margin, so that a floor just inside it is
// still found whole; the result is then checked against the range with a smaller margin.
constexpr double kSearchPitchLo = -25, kSearchPitchHi = 72, kSearchRoll = 37;
constexpr double kAcceptPitchLo = -20, kAcceptPitchHi = 65, kAcceptRoll = 30;
constexpr double kHeightBinM = 0.02;
constexpr int kHeightBins = 1000; // 0..20 m

/// Blocks of `block` pixels, of which only every `stride`-th row and column is sampled.
struct SampledLayout {
    int width = 0, height = 0, block = 0, stride = 1, cols = 0, rows = 0;
    std::vector<std::uint32_t> cellOfPixel; ///< kSkip for pixels not sampled
};

std::shared_ptr<const SampledLayout> sampledLayoutFor(int width, int height)
{
    static std::mutex mutex;
    static std::vector<std::shared_ptr<const SampledLayout>> cache;
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& l : cache)
        if (l->width == width && l->height == height)
            return l;
    auto l = std::make_shared<SampledLayout>();
    l->width = width;
    l->height = height;
    // About 64 blocks across (windows of 2 x 2 blocks: 32 windows across, overlapping by one
    // block), and at most ~80k sampled points whatever the resolution.
    l->block = std::max(4, int(std::lround(width / 64.0)));
    l->stride = std::max(1, int(std::lround(std::sqrt(double(width) * double(height) / 80000.0))));
    l->cols = (width + l->block - 1) / l->block;
    l->rows = (height + l->block - 1) / l->block;
    l->cellOfPixel.assign(std::size_t(width) * std::size_t(height), kSkip);
    for (int v = 0; v < height; v += l->stride)
        for (int u = 0; u < width; u += l->stride)
            l->cellOfPixel[std::size_t(v) * std::size_t(width) + std::size_t(u)] =
                std::uint32_t((v / l->block) * l->cols + u / l->block);
    cache.push_back(l);
    if (cache.size() > 6)
        cache.erase(cache.begin());
    return l;
}

/// A point whose depth stands apart from its row neighbours (two pixels each side): the median of
/// those is more than 3% of the depth away. These are a real sensor's phase-unwrapping errors
/// and flying pixels (the ADSD3500's short-range mode has a few percent of them at 2 m, some in
/// pairs); one of them in a window's moments outweighs the noise of all the others.
bool isSpike(const PointSet& pts, std::size_t i, std::uint32_t rowStart, std::uint32_t rowEnd)
{
    const std::uint32_t* P = pts.pixel.data();
    const float* Z = pts.z.data();
    const std::uint32_t p = P[i];
    float sum = 0, lo = std::numeric_limits<float>::max(), hi = -lo;
    int n = 0;
    auto take = [&](std::size_t j) {
        const float z = Z[j];
        sum += z;
        lo = std::min(lo, z);
        hi = std::max(hi, z);
        ++n;
    };
    // Points come in pixel order: the neighbours within two pixels are the two points before
    // and after, when they are in the row and that near.
    for (std::size_t j = i >= 2 ? i - 2 : 0; j < i; ++j)
        if (P[j] >= rowStart && p - P[j] <= 2)
            take(j);
    for (std::size_t j = i + 1; j <= i + 2 && j < pts.size(); ++j)
        if (P[j] < rowEnd && P[j] - p <= 2)
            take(j);
    if (n < 2)
        return false;
    // The median of 2, 3 or 4 values: without the extremes, their mean.
    const float median = n == 2 ? 0.5f * sum : n == 3 ? sum - lo - hi : 0.5f * (sum - lo - hi);
    return std::abs(Z[i] - median) > 0.03f * std::abs(Z[i]);
}

struct Window {
    Eigen::Vector3f normal;   ///< towards the camera
    Eigen::Vector3f centroid;
    float weight;             ///< points it stands for (sampling and the 4-fold overlap undone)
    int bx, by;               ///< top-left block
};

/// Planar windows of 2 x 2 blocks.
std::vector<Window> planarWindows(const std::vector<Moments>& cells, const SampledLayout& l)
{
    std::vector<Window> out;
    out.reserve(std::size_t(l.cols) * std::size_t(l.rows));
    const double full = double(l.block * l.block) / double(l.stride * l.stride) * 4;
    const float scale = float(l.stride * l.stride) / 4.0f;
    for (int by = 0; by + 1 < l.rows; ++by)
        for (int bx = 0; bx + 1 < l.cols; ++bx) {
            Moments m = cells[std::size_t(by) * l.cols + bx];
            m.add(cells[std::size_t(by) * l.cols + bx + 1]);
            m.add(cells[std::size_t(by + 1) * l.cols + bx]);
            m.add(cells[std::size_t(by + 1) * l.cols + bx + 1]);
            const double n = m.count();
            if (n < 0.5 * full || n < 6)
                continue;
            const Eigen::Vector3d c = m.centroid();
            Eigen::Matrix3d C;
            C(0, 0) = m.s[4] / n - c.x() * c.x();
            C(0, 1) = C(1, 0) = m.s[5] / n - c.x() * c.y();
            C(0, 2) = C(2, 0) = m.s[6] / n - c.x() * c.z();
            C(1, 1) = m.s[7] / n - c.y() * c.y();
            C(1, 2) = C(2, 1) = m.s[8] / n - c.y() * c.z();
            C(2, 2) = m.s[9] / n - c.z() * c.z();
            Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
            es.computeDirect(C);
            const Eigen::Vector3d ev = es.eigenvalues();
            // A plane: the spread across it is small next to the spread along it (a window
            // across an edge or a depth jump is not).
            if (!(ev(1) > 1e-12) || ev(0) > 0.25 * ev(1))
                continue;
            Eigen::Vector3d normal = es.eigenvectors().col(0).normalized();
            if (normal.dot(c) > 0)
                normal = -normal;
            if (!normal.allFinite())
                continue;
            out.push_back({normal.cast<float>(), c.cast<float>(), float(n) * scale, bx, by});
        }
    return out;
}

/// Mean of the window normals around `axis`, in shrinking cones.
Eigen::Vector3d meanShiftNormal(const std::vector<Window>& windows, Eigen::Vector3d axis)
{
    for (const double radius : {8.0, 5.0, 3.5, 3.5}) {
        const float minCos = float(std::cos(radius * kDeg));
        Eigen::Vector3d sum(0, 0, 0);
        const Eigen::Vector3f a = axis.cast<float>();
        for (const Window& w : windows)
            if (w.normal.dot(a) >= minCos)
                sum += double(w.weight) * w.normal.cast<double>();
        if (sum.norm() <= 0)
            break;
        axis = sum.normalized();
    }
    return axis;
}

/// The dense normal directions among the windows that a supported rig's floor could have, the
/// densest first: usually one (floor, desks and box tops are parallel), more when the cloud
/// bends them apart (an uncorrected lens) or a surface is tilted. `weight` is the first's.
std::vector<Eigen::Vector3d> upwardNormals(const std::vector<Window>& windows, double minWeight, double& weight)
{
    const int np = int(kSearchPitchHi - kSearchPitchLo), nr = int(2 * kSearchRoll);
    std::vector<double> h(std::size_t(np) * nr, 0.0);
    for (const Window& w : windows) {
        const Eigen::Vector3d n = w.normal.cast<double>();
        if (upwardAxis(n).dot(n) < 0)
            continue; // faces down (a ceiling, the underside of a desk): not a floor
        double pitch, roll;
        pitchRollOfAxis(n, pitch, roll);
        const int pi = int(std::floor(pitch - kSearchPitchLo)), ri = int(std::floor(roll + kSearchRoll));
        if (pi < 0 || pi >= np || ri < 0 || ri >= nr)
            continue;
        h[std::size_t(pi) * nr + ri] += w.weight;
    }
    // 5 x 5 box sums (separable), then the best bin.
    auto boxSum = [](const std::vector<double>& in, int rows, int cols, bool alongRows) {
        std::vector<double> out(in.size(), 0.0);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < cols; ++c) {
                double s = 0;
                for (int k = -2; k <= 2; ++k) {
                    const int rr = alongRows ? r : r + k, cc = alongRows ? c + k : c;
                    if (rr >= 0 && rr < rows && cc >= 0 && cc < cols)
                        s += in[std::size_t(rr) * cols + cc];
                }
                out[std::size_t(r) * cols + c] = s;
            }
        return out;
    };
    std::vector<double> smooth = boxSum(boxSum(h, np, nr, true), np, nr, false);
    std::vector<Eigen::Vector3d> out;
    weight = 0;
    // Peaks, each suppressing its neighbourhood (10 deg); later ones need a fifth of the first.
    for (int k = 0; k < 4; ++k) {
        const auto best = std::max_element(smooth.begin(), smooth.end());
        if (k == 0)
            weight = *best;
        if (!(*best >= minWeight) || (k > 0 && *best < 0.2 * weight))
            break;
        const int at = int(best - smooth.begin()), pi = at / nr, ri = at % nr;
        const Eigen::Vector3d peak = meanShiftNormal(
            windows, axisFromPitchRoll(kSearchPitchLo + pi + 0.5, -kSearchRoll + ri + 0.5));
        bool distinct = true;
        for (const Eigen::Vector3d& o : out)
            distinct = distinct && o.dot(peak) < std::cos(4.0 * kDeg);
        if (distinct)
            out.push_back(peak);
        for (int a = std::max(0, pi - 10); a <= std::min(np - 1, pi + 10); ++a)
            for (int b = std::max(0, ri - 10); b <= std::min(nr - 1, ri + 10); ++b)
                smooth[std::size_t(a) * nr + b] = 0;
    }
    return out;
}

struct HeightGroup {
    double support = 0;
    int first = 0, last = 0, peak = 0;
};

/// Groups of horizontal windows by height below the camera (2 cm bins, gaps up to 4 cm inside).
std::vector<HeightGroup> heightGroups(const std::vector<Window>& windows, const Eigen::Vector3d& axis,
                                      double maxAngleDeg)
{
    std::vector<double> bins(kHeightBins, 0.0);
    const Eigen::Vector3f a = axis.cast<float>();
    const float minCos = float(std::cos(maxAngleDeg * kDeg));
    for (const Window& w : windows) {
        if (w.normal.dot(a) < minCos)
            continue;
        const double height = -double(a.dot(w.centroid));
        if (!(height >= 0 && height < kHeightBins * kHeightBinM))
            continue; // also NaN (points of an absurd cloud)
        bins[std::size_t(height / kHeightBinM)] += w.weight;
    }
    std::vector<HeightGroup> groups;
    int gap = 1000;
    for (int b = 0; b < kHeightBins; ++b) {
        if (bins[std::size_t(b)] <= 0) {
            ++gap;
            continue;
        }
        if (gap > 2 || groups.empty())
            groups.push_back({0, b, b, b});
        HeightGroup& g = groups.back();
        g.support += bins[std::size_t(b)];
        g.last = b;
        if (bins[std::size_t(b)] > bins[std::size_t(g.peak)])
            g.peak = b;
        gap = 0;
    }
    return groups;
}

/// Least-squares plane of the blocks of the selected windows; with `fixedNormal` only its
/// offset is fitted. Returns false when degenerate.
bool fitBlocks(const std::vector<Moments>& cells, const SampledLayout& l, const std::vector<const Window*>& sel,
               const Eigen::Vector3d& orient, const Eigen::Vector3d* fixedNormal, Plane& out,
               Eigen::Vector3d& centroid)
{
    std::vector<std::uint8_t> used(cells.size(), 0);
    Moments sum;
    for (const Window* w : sel)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
                const std::size_t c = std::size_t(w->by + dy) * l.cols + std::size_t(w->bx + dx);
                if (!used[c]) {
                    used[c] = 1;
                    sum.add(cells[c]);
                }
            }
    if (sum.count() < 3)
        return false;
    centroid = sum.centroid();
    if (fixedNormal) {
        out.normal = *fixedNormal;
        out.d = -fixedNormal->dot(centroid);
        return true;
    }
    Plane like;
    like.normal = orient;
    return sum.plane(like, out);
}

/// Vertical planes among the windows: walls and the sides of furniture, fitted only where
/// they stand at least 0.5 m above the floor (below, the floor's multipath bends them too).
/// The largest first, up to three, each with at least `minSupport` points.
std::vector<VerticalPlane> findWalls(const std::vector<Window>& windows, const std::vector<Moments>& cells,
                                     const SampledLayout& l, const Plane& floor, double minSupport)
{
    const Eigen::Vector3d up = floor.normal, a1 = up.unitOrthogonal(), a2 = up.cross(a1);
    const double maxTilt = std::sin(6.0 * kDeg);
    auto standing = [&](const Window& w) {
        const double h = floor.distance(w.centroid.cast<double>());
        return h >= 0.5 && h <= 3.0 && std::abs(double(w.normal.cast<double>().dot(up))) <= maxTilt;
    };
    constexpr int kBins = 180; // 2 deg of azimuth about the floor's normal
    auto azimuthBin = [&](const Eigen::Vector3d& n) {
        const double t = std::atan2(n.dot(a2), n.dot(a1));
        return std::clamp(int(std::floor((t + M_PI) / (2 * M_PI) * kBins)), 0, kBins - 1);
    };
    std::vector<const Window*> vertical;
    std::vector<int> binOf;
    std::vector<double> hist(kBins, 0.0);
    for (const Window& w : windows)
        if (standing(w)) {
            vertical.push_back(&w);
            binOf.push_back(azimuthBin(w.normal.cast<double>()));
            hist[std::size_t(binOf.back())] += w.weight;
        }
    std::vector<VerticalPlane> out;
    while (out.size() < 3 && !vertical.empty()) {
        std::vector<double> smooth(kBins, 0.0);
        for (int b = 0; b < kBins; ++b)
            for (int k = -1; k <= 1; ++k)
                smooth[std::size_t(b)] += hist[std::size_t((b + k + kBins) % kBins)];
        const int peak = int(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
        if (!(smooth[std::size_t(peak)] >= minSupport))
            break;
        for (int k = -5; k <= 5; ++k) // 10 deg either side: the next wall is another direction
            hist[std::size_t((peak + k + kBins) % kBins)] = 0;
        // The direction's windows, at the offset most of them share (parallel walls have the
        // same direction at other offsets): a 4 cm slab, then free least-squares refits.
        std::vector<std::pair<double, double>> offsets; // (offset along the mean normal, weight)
        Eigen::Vector3d mean(0, 0, 0);
        std::vector<const Window*> sel;
        for (std::size_t i = 0; i < vertical.size(); ++i) {
            const int d = std::abs(binOf[i] - peak);
            if (std::min(d, kBins - d) <= 3) {
                sel.push_back(vertical[i]);
                mean += double(vertical[i]->weight) * vertical[i]->normal.cast<double>();
            }
        }
        if (sel.size() < 3 || !(mean.norm() > 0))
            continue;
        mean.normalize();
        for (const Window* w : sel)
            offsets.push_back({mean.dot(w->centroid.cast<double>()), w->weight});
        std::sort(offsets.begin(), offsets.end());
        double best = 0, bestAt = offsets.front().first, run = 0;
        for (std::size_t i = 0, j = 0; i < offsets.size(); ++i) {
            run += offsets[i].second;
            while (offsets[i].first - offsets[j].first > 0.04)
                run -= offsets[j++].second;
            if (run > best)
                best = run, bestAt = 0.5 * (offsets[i].first + offsets[j].first);
        }
        Plane wall;
        wall.normal = mean;
        wall.d = -bestAt;
        const float minCos = float(std::cos(kWallFacingDeg * kDeg));
        auto onWall = [&](const Window* w, double tol) {
            return std::abs(wall.distance(w->centroid.cast<double>())) <= tol &&
                   w->normal.dot(wall.normal.cast<float>()) >= minCos;
        };
        double support = 0, low = 0, high = 0;
        bool ok = false;
        for (const double tol : {0.04, 0.03, 0.02, 0.02}) {
            std::vector<const Window*> on;
            support = 0;
            low = 1e9, high = -1e9;
            for (const Window* w : vertical)
                if (onWall(w, tol)) {
                    on.push_back(w);
                    support += w->weight;
                    const double h = floor.distance(w->centroid.cast<double>());
                    low = std::min(low, h), high = std::max(high, h);
                }
            Plane refit;
            Eigen::Vector3d centroid;
            ok = on.size() >= 3 && fitBlocks(cells, l, on, wall.normal, nullptr, refit, centroid);
            if (!ok)
                break;
            wall = refit;
        }
        if (ok && support >= minSupport && std::abs(wall.normal.dot(up)) <= maxTilt) {
            out.push_back({wall.towardsCamera(), std::size_t(support), low, high});
            // Its windows are taken: the next direction's selection must not pull them in.
            std::vector<const Window*> rest;
            std::vector<int> restBins;
            for (std::size_t i = 0; i < vertical.size(); ++i)
                if (!onWall(vertical[i], 0.02)) {
                    rest.push_back(vertical[i]);
                    restBins.push_back(binOf[i]);
                }
            vertical = std::move(rest);
            binOf = std::move(restBins);
        }
    }
    std::sort(out.begin(), out.end(),
              [](const VerticalPlane& a, const VerticalPlane& b) { return a.support > b.support; });
    return out;
}

} // namespace

Eigen::Vector3d axisFromPitchRoll(double pitchDeg, double rollDeg)
{
    const double p = pitchDeg * kDeg, r = rollDeg * kDeg;
    return {std::cos(p) * std::sin(r), -std::cos(p) * std::cos(r), -std::sin(p)};
}

Eigen::Vector3d upwardAxis(const Eigen::Vector3d& axis)
{
    const Eigen::Vector3d a = axis.normalized();
    const bool flip = a.y() > 1e-12 || (std::abs(a.y()) <= 1e-12 && a.z() > 0);
    return flip ? Eigen::Vector3d(-a) : a;
}

void pitchRollOfAxis(const Eigen::Vector3d& axis, double& pitchDeg, double& rollDeg)
{
    const Eigen::Vector3d a = upwardAxis(axis);
    pitchDeg = std::asin(std::clamp(-a.z(), -1.0, 1.0)) / kDeg;
    rollDeg = std::atan2(a.x(), -a.y()) / kDeg;
}

FloorEstimate estimateFloor(const PointSet& pts, const FloorSearch& search)
{
    FloorEstimate e;
    if (pts.width <= 0 || pts.height <= 0 || pts.size() < 3) {
        e.failure = "too few valid points";
        return e;
    }
    const auto layoutPtr = sampledLayoutFor(pts.width, pts.height);
    const SampledLayout& l = *layoutPtr;
    if (l.cols < 2 || l.rows < 2) {
        e.failure = "the image is too small to find a floor in";
        return e;
    }

    // Moments of the sampled points per block (points come in pixel order: runs share a block).
    // Only the sampled rows are visited: the first point of each is found by bisection.
    std::vector<Moments> cells(std::size_t(l.cols) * std::size_t(l.rows));
    {
        const std::uint32_t* cellOf = l.cellOfPixel.data();
        const std::uint32_t* P = pts.pixel.data();
        const std::size_t n = pts.size();
        Moments run;
        std::uint32_t runCell = kSkip;
        std::size_t i = 0;
        for (int v = 0; v < l.height && i < n; v += l.stride) {
            const std::uint32_t rowStart = std::uint32_t(v) * std::uint32_t(l.width);
            const std::uint32_t rowEnd = rowStart + std::uint32_t(l.width);
            i = std::size_t(std::lower_bound(P + i, P + n, rowStart) - P);
            for (; i < n && P[i] < rowEnd; ++i) {
                const std::uint32_t c = cellOf[P[i]];
                if (c == kSkip || isSpike(pts, i, rowStart, rowEnd))
                    continue;
                if (c != runCell) {
                    if (runCell != kSkip)
                        cells[runCell].add(run);
                    run = Moments{};
                    runCell = c;
                }
                run.add(pts.x[i], pts.y[i], pts.z[i]);
            }
        }
        if (runCell != kSkip)
            cells[runCell].add(run);
    }
    const std::vector<Window> windows = planarWindows(cells, l);
    const double minSupport = double(std::max<std::size_t>(3, search.minSupport));

    // 1. The floor's orientation.
    const bool known = search.knownAxis.norm() > 1e-9;
    std::vector<Eigen::Vector3d> orientations;
    if (known) {
        orientations.push_back(upwardAxis(search.knownAxis));
    } else {
        double weight = 0;
        orientations = upwardNormals(windows, minSupport, weight);
        if (orientations.empty()) {
            std::ostringstream os;
            os << "no upward-facing surface: no plane with at least " << std::size_t(minSupport)
               << " points faces like the floor of a camera pitched " << kFloorMinPitchDeg << " to "
               << kFloorMaxPitchDeg << " deg and rolled up to +-" << kFloorMaxRollDeg << " deg (best "
               << std::size_t(weight) << ")";
            e.failure = os.str();
            return e;
        }
    }

    // 2. The horizontal planes along each orientation; the floor is the farthest one below the
    //    camera with enough support (desks and box tops are nearer).
    const double groupAngle = 8.0;
    std::vector<std::vector<HeightGroup>> groupsOf;
    double largest = 0;
    for (const Eigen::Vector3d& o : orientations) {
        groupsOf.push_back(heightGroups(windows, o, groupAngle));
        for (const HeightGroup& g : groupsOf.back())
            largest = std::max(largest, g.support);
    }
    const double floorMin = std::max(minSupport, 0.1 * largest);
    const HeightGroup* floor = nullptr;
    Eigen::Vector3d axis = orientations.front();
    for (std::size_t k = 0; k < orientations.size(); ++k)
        for (const HeightGroup& g : groupsOf[k]) {
            if (k == 0 && g.support >= std::max(minSupport * 0.2, 0.01 * largest))
                e.planes.push_back({(g.peak + 0.5) * kHeightBinM, std::size_t(g.support)});
            if (g.support >= floorMin && (!floor || g.peak > floor->peak)) {
                floor = &g;
                axis = orientations[k];
            }
        }
    if (!floor) {
        std::ostringstream os;
        os << "no floor: no horizontal plane has " << std::size_t(minSupport) << " points (largest "
           << std::size_t(largest) << ")";
        e.failure = os.str();
        return e;
    }

    // 3. Its plane: the windows of the group near its peak, then the windows on that plane.
    const float minCos = float(std::cos(groupAngle * kDeg));
    std::vector<const Window*> sel;
    const double peakH = (floor->peak + 0.5) * kHeightBinM;
    for (const Window& w : windows) {
        const double height = -double(axis.cast<float>().dot(w.centroid));
        if (w.normal.dot(axis.cast<float>()) >= minCos && std::abs(height - peakH) <= 0.04)
            sel.push_back(&w);
    }
    Plane plane;
    Eigen::Vector3d centroid;
    if (!fitBlocks(cells, l, sel, axis, known ? &axis : nullptr, plane, centroid)) {
        e.failure = "no floor: the floor's plane could not be fitted";
        return e;
    }
    // Refits on the windows on the plane. Multipath only lengthens ranges, so floor bent by it
    // lies beyond the plane (negative side): that side is trimmed tighter, the last rounds to
    // a few millimetres (window centroids average a hundred points or more: their noise is small).
    const double beyond[4] = {0.015, 0.008, 0.005, 0.004}, before[4] = {0.015, 0.012, 0.010, 0.010};
    for (int round = 0; round < 4; ++round) {
        const Eigen::Vector3f n = plane.normal.cast<float>();
        const float cos5 = float(std::cos(5.0 * kDeg));
        std::vector<const Window*> on;
        for (const Window& w : windows) {
            const double r = plane.distance(w.centroid.cast<double>());
            if (w.normal.dot(n) >= cos5 && r >= -beyond[round] && r <= before[round])
                on.push_back(&w);
        }
        Plane refit;
        Eigen::Vector3d c2;
        if (on.size() < 3 || !fitBlocks(cells, l, on, plane.normal, known ? &axis : nullptr, refit, c2))
            break;
        plane = refit;
        centroid = c2;
        sel = std::move(on);
    }
    plane = plane.towardsCamera();
    e.axis = plane.normal;
    e.floor = plane;
    e.centroid = centroid;
    double support = 0;
    for (const Window* w : sel)
        support += w->weight;
    e.support = std::size_t(support);
    pitchRollOfAxis(e.axis, e.pitchDeg, e.rollDeg);
    if (e.axis.dot(upwardAxis(e.axis)) < 0 || plane.d <= 0) {
        e.failure = "no floor: the horizontal plane found is above the camera";
        return e;
    }
    if (!known && (e.pitchDeg < kAcceptPitchLo || e.pitchDeg > kAcceptPitchHi || std::abs(e.rollDeg) > kAcceptRoll)) {
        std::ostringstream os;
        os.setf(std::ios::fixed);
        os.precision(1);
        os << "no floor: the largest horizontal surface faces a camera pitched " << e.pitchDeg
           << " deg and rolled " << e.rollDeg << " deg, outside the supported " << kFloorMinPitchDeg << " to "
           << kFloorMaxPitchDeg << " deg and +-" << kFloorMaxRollDeg << " deg";
        e.failure = os.str();
        return e;
    }
    e.walls = findWalls(windows, cells, l, plane, minSupport);
    e.found = true;
    return e;
}

void refitWalls(const PointSet& pts, const Plane& floor, std::vector<VerticalPlane>& walls)
{
    const Plane f = floor.towardsCamera();
    std::vector<std::size_t> tall;
    for (std::size_t k = 0; k < walls.size(); ++k)
        if (walls[k].highM - walls[k].lowM >= kWallMinSpanM)
            tall.push_back(k);
    if (tall.empty() || pts.size() == 0)
        return;
    // The points 0.5-3 m above the floor, in blocks of the estimator's size.
    std::vector<std::uint32_t> band;
    band.reserve(pts.size() / 2);
    const float nx = float(f.normal.x()), ny = float(f.normal.y()), nz = float(f.normal.z()), nd = float(f.d);
    for (std::size_t i = 0; i < pts.size(); ++i) {
        const float h = nx * pts.x[i] + ny * pts.y[i] + nz * pts.z[i] + nd;
        if (h >= 0.5f && h <= 3.0f)
            band.push_back(std::uint32_t(i));
    }
    const int block = sampledLayoutFor(pts.width, pts.height)->block;
    const BlockGrid grid(pts, band, *blockLayoutFor(pts.width, pts.height, block));
    const double minPoints = 0.25 * double(block) * double(block);
    // A block is the wall's when its own plane faces the same way (as the windows in
    // findWalls): not one across the wall's edge with the ceiling or a corner. Each block's
    // normal is found once, when a wall first asks for it.
    const double minCos = std::cos(kWallFacingDeg * kDeg);
    std::vector<Eigen::Vector3d> normalOf(grid.cellCount(), Eigen::Vector3d::Zero());
    auto facing = [&](std::size_t i, const Plane& wall) {
        if (normalOf[i].isZero())
            normalOf[i] = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(grid.cell(i).covariance()).eigenvectors().col(0);
        return std::abs(normalOf[i].dot(wall.normal)) >= minCos;
    };
    for (const std::size_t k : tall) {
        Plane wall = walls[k].plane;
        bool ok = true;
        for (int round = 0; round < 2 && ok; ++round) {
            Moments on;
            for (std::size_t i = 0; i < grid.cellCount(); ++i) {
                const Moments& c = grid.cell(i);
                if (c.count() >= minPoints && std::abs(wall.distance(c.centroid())) <= 0.02 && facing(i, wall))
                    on.add(c);
            }
            Plane refit;
            ok = on.count() >= 0.5 * double(walls[k].support) && on.plane(wall, refit);
            if (ok)
                wall = refit;
        }
        if (ok)
            walls[k].plane = wall.towardsCamera();
    }
}

std::vector<Eigen::Vector3d> plumbWallNormals(const std::vector<VerticalPlane>& walls,
                                              const Eigen::Vector3d& floorNormal, double maxCorrectionDeg)
{
    const Eigen::Vector3d n = floorNormal.normalized();
    std::vector<Eigen::Vector3d> plumb;
    for (const VerticalPlane& w : walls)
        if (w.highM - w.lowM >= kWallMinSpanM && std::abs(w.plane.normal.dot(n)) <= std::sin(kWallPlumbDeg * kDeg))
            plumb.push_back(w.plane.normal.normalized());
    auto movesLittle = [&](const std::vector<Eigen::Vector3d>& use) {
        const Eigen::Vector3d m = perpendicularToWalls(n, use);
        return m.allFinite() && m.dot(n) >= std::cos(maxCorrectionDeg * kDeg);
    };
    // Two walls at least 20 deg apart (the first with the largest of the others that is).
    for (std::size_t k = 1; k < plumb.size(); ++k)
        if (std::abs(plumb[0].dot(plumb[k])) <= std::cos(20.0 * kDeg)) {
            const std::vector<Eigen::Vector3d> two{plumb[0], plumb[k]};
            if (movesLittle(two))
                return two;
            break;
        }
    for (const Eigen::Vector3d& w : plumb)
        if (movesLittle({w}))
            return {w};
    return {};
}

Eigen::Vector3d perpendicularToWalls(const Eigen::Vector3d& normal, const std::vector<Eigen::Vector3d>& walls)
{
    Eigen::Vector3d m = normal;
    if (walls.size() >= 2)
        m = walls[0].normalized().cross(walls[1].normalized());
    else if (walls.size() == 1)
        m = normal - walls[0].normalized() * walls[0].normalized().dot(normal);
    if (!(m.norm() > 1e-9))
        return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()); // parallel walls
    m.normalize();
    return m.dot(normal) < 0 ? Eigen::Vector3d(-m) : m;
}

} // namespace tofmpi
