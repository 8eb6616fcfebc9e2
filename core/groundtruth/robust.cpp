#include "groundtruth/robust.h"

#include "groundtruth/floor_axis.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace tofmpi {

namespace {
/// The second differences of every other pixel of every `rowStep`-th row.
template <typename T>
void secondDifferences(const cv::Mat& depth, int rowStep, std::vector<float>& v)
{
    for (int y = 0; y < depth.rows; y += rowStep) {
        const T* row = depth.ptr<T>(y);
        for (int x = 1; x + 1 < depth.cols; x += 2) {
            const float a = float(row[x - 1]), b = float(row[x]), c = float(row[x + 1]);
            if (!(a > 0) || !(b > 0) || !(c > 0))
                continue;
            const float q = std::abs(a - 2 * b + c) / b;
            if (q < 0.1f) // not across a depth edge
                v.push_back(q);
        }
    }
}
} // namespace

double estimateRelativeNoise(const cv::Mat& depthMm)
{
    // Every 4th row, fewer on large images: about 40k differences at most give the median to
    // better than 1%.
    const std::size_t perRow = std::size_t(std::max(0, depthMm.cols - 1) / 2);
    const int rowStep = std::max<int>(4, int(perRow * std::size_t(depthMm.rows) / 40000));
    std::vector<float> v;
    v.reserve(perRow * std::size_t(depthMm.rows / rowStep + 1));
    if (depthMm.type() == CV_32FC1)
        secondDifferences<float>(depthMm, rowStep, v);
    else if (depthMm.type() == CV_16UC1)
        secondDifferences<std::uint16_t>(depthMm, rowStep, v);
    else
        return 0;
    if (v.size() < 100)
        return 0;
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    // a - 2b + c of i.i.d. noise has variance 6 sigma^2.
    return 1.4826 * v[v.size() / 2] / std::sqrt(6.0);
}

void Moments::add(const Moments& o)
{
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] += o.s[i];
}

Eigen::Matrix3d Moments::covariance() const
{
    const Eigen::Vector3d c = centroid();
    const double n = s[0];
    Eigen::Matrix3d C;
    C(0, 0) = s[4] / n - c.x() * c.x();
    C(0, 1) = C(1, 0) = s[5] / n - c.x() * c.y();
    C(0, 2) = C(2, 0) = s[6] / n - c.x() * c.z();
    C(1, 1) = s[7] / n - c.y() * c.y();
    C(1, 2) = C(2, 1) = s[8] / n - c.y() * c.z();
    C(2, 2) = s[9] / n - c.z() * c.z();
    return C;
}

bool Moments::plane(const Plane& orientLike, Plane& out) const
{
    if (s[0] < 3)
        return false;
    const Eigen::Vector3d c = centroid();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(covariance());
    if (es.info() != Eigen::Success || !(es.eigenvalues()(1) > 1e-14))
        return false;
    Eigen::Vector3d normal = es.eigenvectors().col(0).normalized();
    if (normal.dot(orientLike.normal) < 0)
        normal = -normal;
    out.normal = normal;
    out.d = -normal.dot(c);
    return std::isfinite(out.d);
}

bool Moments::heldPlane(const Eigen::Vector3d& normal, const Eigen::Vector3d* tilt, Plane& out) const
{
    if (s[0] < 3)
        return false;
    const Eigen::Vector3d c = centroid();
    Eigen::Vector3d n = normal;
    if (tilt) {
        // Least squares of the heights along `normal` over the coordinate along `tilt`.
        const Eigen::Matrix3d C = covariance();
        const double var = tilt->dot(C * *tilt);
        if (!(var > 1e-14))
            return false;
        n = normal - (normal.dot(C * *tilt) / var) * *tilt;
    }
    n.normalize();
    out.normal = n;
    out.d = -n.dot(c);
    return out.normal.allFinite() && std::isfinite(out.d);
}

BlockLayout::BlockLayout(int width, int height, int blockSize)
    : block(std::max(1, blockSize)), cols((width + block - 1) / block), rows((height + block - 1) / block),
      cellOfPixel(std::size_t(std::max(0, width)) * std::size_t(std::max(0, height)))
{
    std::vector<std::uint32_t> colCell(std::size_t(std::max(0, width)));
    for (int u = 0; u < width; ++u)
        colCell[std::size_t(u)] = std::uint32_t(u / block);
    for (int v = 0; v < height; ++v) {
        const std::uint32_t rowBase = std::uint32_t((v / block) * cols);
        std::uint32_t* out = cellOfPixel.data() + std::size_t(v) * std::size_t(width);
        for (int u = 0; u < width; ++u)
            out[u] = rowBase + colCell[std::size_t(u)];
    }
}

std::shared_ptr<const BlockLayout> blockLayoutFor(int width, int height, int block)
{
    static std::mutex mutex;
    static std::vector<std::shared_ptr<const BlockLayout>> cache;
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& l : cache)
        if (l->block == std::max(1, block) && l->cellOfPixel.size() == std::size_t(width) * std::size_t(height) &&
            l->cols == (width + l->block - 1) / l->block && l->rows == (height + l->block - 1) / l->block)
            return l;
    auto layout = std::make_shared<const BlockLayout>(width, height, block);
    cache.push_back(layout);
    if (cache.size() > 8)
        cache.erase(cache.begin());
    return layout;
}

BlockGrid::BlockGrid(const PointSet& pts, const std::vector<std::uint32_t>& indices, const BlockLayout& layout)
    : layout_(layout), cells_(std::size_t(layout.cols) * std::size_t(layout.rows))
{
    // Points come in pixel order, so neighbours share a cell: accumulate a run in registers and
    // flush it when the cell changes.
    const std::uint32_t* cellOfPixel = layout.cellOfPixel.data();
    Moments run;
    std::uint32_t runCell = 0;
    for (std::uint32_t i : indices) {
        const std::uint32_t c = cellOfPixel[pts.pixel[i]];
        if (c != runCell && run.count() > 0) {
            cells_[runCell].add(run);
            run = Moments{};
        }
        runCell = c;
        run.add(pts.x[i], pts.y[i], pts.z[i]);
    }
    if (run.count() > 0)
        cells_[runCell].add(run);
}

std::vector<std::uint8_t> blockNormalsAgree(const PointSet& pts, const std::vector<std::uint32_t>& indices,
                                            const BlockLayout& layout, const Eigen::Vector3d& normal,
                                            double maxAngleDeg)
{
    // Centroid sums only (the normals need no second moments): 4 numbers a cell.
    const int cols = layout.cols, rows = layout.rows;
    std::vector<std::array<float, 4>> cells(std::size_t(cols) * std::size_t(rows), {0, 0, 0, 0});
    const std::uint32_t* cellOfPixel = layout.cellOfPixel.data();
    {
        // Runs of neighbours share a cell: summed in registers, stored when the cell changes.
        std::uint32_t runCell = 0;
        float n = 0, sx = 0, sy = 0, sz = 0;
        for (std::uint32_t i : indices) {
            const std::uint32_t c = cellOfPixel[pts.pixel[i]];
            if (c != runCell) {
                auto& m = cells[runCell];
                m[0] += n, m[1] += sx, m[2] += sy, m[3] += sz;
                n = sx = sy = sz = 0;
                runCell = c;
            }
            n += 1;
            sx += pts.x[i];
            sy += pts.y[i];
            sz += pts.z[i];
        }
        auto& m = cells[runCell];
        m[0] += n, m[1] += sx, m[2] += sy, m[3] += sz;
    }
    const double minCos = std::cos(maxAngleDeg * M_PI / 180.0);
    const float minPoints = 0.25f * float(layout.block * layout.block);
    std::vector<std::uint8_t> ok(cells.size(), 1);
    auto centroid = [&](int bx, int by, Eigen::Vector3d& c) {
        if (bx < 0 || by < 0 || bx >= cols || by >= rows)
            return false;
        const auto& m = cells[std::size_t(by) * cols + bx];
        if (m[0] < minPoints)
            return false;
        c = Eigen::Vector3d(m[1], m[2], m[3]) / m[0];
        return true;
    };
    for (int by = 0; by < rows; ++by)
        for (int bx = 0; bx < cols; ++bx) {
            Eigen::Vector3d c, l, r, t, b;
            if (!centroid(bx, by, c))
                continue; // too few points to judge: the connectivity filter decides
            // Central differences where both neighbours exist, one-sided otherwise.
            const bool hl = centroid(bx - 1, by, l), hr = centroid(bx + 1, by, r);
            const bool ht = centroid(bx, by - 1, t), hb = centroid(bx, by + 1, b);
            if (!(hl || hr) || !(ht || hb))
                continue;
            const Eigen::Vector3d du = (hr ? r : c) - (hl ? l : c);
            const Eigen::Vector3d dv = (hb ? b : c) - (ht ? t : c);
            const Eigen::Vector3d n = du.cross(dv);
            const double len = n.norm();
            ok[std::size_t(by) * cols + bx] = len > 0 && std::abs(n.dot(normal)) >= minCos * len;
        }
    return ok;
}

RawVector<std::uint32_t> bandInOkCells(const PointSet& pts, const Plane& plane, double threshold,
                                       const BlockLayout& layout, const std::vector<std::uint8_t>& ok,
                                       RawVector<float>* residuals, cv::Mat* withinMask, std::size_t* within)
{
    RawVector<std::uint32_t> band(pts.size() + 1);
    if (residuals)
        residuals->resize(pts.size() + 1);
    if (withinMask)
        *withinMask = cv::Mat::zeros(pts.height, pts.width, CV_8UC1);
    const float nx = float(plane.normal.x()), ny = float(plane.normal.y()), nz = float(plane.normal.z());
    const float fd = float(plane.d), t = float(threshold);
    const std::uint32_t* cellOf = layout.cellOfPixel.data();
    const std::uint8_t* good = ok.data();
    const float *X = pts.x.data(), *Y = pts.y.data(), *Z = pts.z.data();
    const std::uint32_t* P = pts.pixel.data();
    std::uint32_t* bi = band.data();
    float* br = residuals ? residuals->data() : nullptr;
    std::uint8_t* mask = withinMask ? withinMask->ptr<std::uint8_t>(0) : nullptr;
    std::size_t k = 0, near = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        // Every point is written; only the kept ones advance the end.
        const float r = nx * X[i] + ny * Y[i] + nz * Z[i] + fd;
        const bool in = std::abs(r) <= t;
        bi[k] = std::uint32_t(i);
        if (br)
            br[k] = r;
        if (mask)
            mask[P[i]] = in ? 255 : 0;
        near += std::size_t(in);
        k += std::size_t(in & (good[cellOf[P[i]]] != 0));
    }
    band.resize(k);
    if (residuals)
        residuals->resize(k);
    if (within)
        *within = near;
    return band;
}

RawVector<std::uint32_t> bandAmong(const PointSet& pts, const RawVector<std::uint32_t>& among, const Plane& plane,
                                   double threshold, RawVector<float>& residuals)
{
    RawVector<std::uint32_t> band(among.size() + 1);
    residuals.resize(among.size() + 1);
    const float nx = float(plane.normal.x()), ny = float(plane.normal.y()), nz = float(plane.normal.z());
    const float fd = float(plane.d), t = float(threshold);
    const float *X = pts.x.data(), *Y = pts.y.data(), *Z = pts.z.data();
    std::uint32_t* bi = band.data();
    float* br = residuals.data();
    std::size_t k = 0;
    for (const std::uint32_t i : among) { // branch-free, as bandInOkCells
        const float r = nx * X[i] + ny * Y[i] + nz * Z[i] + fd;
        bi[k] = i;
        br[k] = r;
        k += std::size_t(std::abs(r) <= t);
    }
    band.resize(k);
    residuals.resize(k);
    return band;
}

SpatialRefineOutcome refinePlaneSpatial(const BlockGrid& g, const Plane& initial, double sigmaRel,
                                        int windowBlocks, double rejectSigma, std::size_t minKept,
                                        const std::vector<Eigen::Vector3d>& perpendicularTo)
{
    SpatialRefineOutcome out;
    out.plane = initial;
    const int cols = g.cols(), rows = g.rows(), h = std::max(0, windowBlocks / 2);
    const std::size_t nCells = g.cellCount();
    Moments all;
    for (std::size_t i = 0; i < nCells; ++i)
        all.add(g.cell(i));
    out.keptPoints = std::size_t(all.count());
    if (all.count() < 3 || !(sigmaRel > 0))
        return out;
    const double capacity = double((2 * h + 1) * (2 * h + 1)) * g.block() * g.block();
    // The residual sum over a window is linear in the plane: n . S + d N, with S the window's
    // coordinate sums and N its count. So the window sums (summed-area tables) are made once,
    // and each round costs four products per cell. Cells whose window is mostly empty have no
    // reliable local mean and are left out.
    struct Window {
        double sx, sy, sz, n;
        std::uint32_t cell;
    };
    std::vector<Window> windows;
    {
        const std::size_t stride = std::size_t(cols) + 1;
        std::vector<std::array<double, 4>> sat(stride * (std::size_t(rows) + 1), {0, 0, 0, 0});
        for (int by = 0; by < rows; ++by) {
            std::array<double, 4> row{0, 0, 0, 0};
            for (int bx = 0; bx < cols; ++bx) {
                const Moments& m = g.at(bx, by);
                row[0] += m.s[1], row[1] += m.s[2], row[2] += m.s[3], row[3] += m.s[0];
                const std::size_t o = std::size_t(by + 1) * stride + std::size_t(bx + 1);
                for (int k = 0; k < 4; ++k)
                    sat[o][std::size_t(k)] = sat[o - stride][std::size_t(k)] + row[std::size_t(k)];
            }
        }
        for (int by = 0; by < rows; ++by) {
            const std::size_t y0 = std::size_t(std::max(0, by - h)), y1 = std::size_t(std::min(rows, by + h + 1));
            for (int bx = 0; bx < cols; ++bx) {
                if (g.at(bx, by).count() <= 0)
                    continue;
                const std::size_t x0 = std::size_t(std::max(0, bx - h)), x1 = std::size_t(std::min(cols, bx + h + 1));
                double w[4];
                for (std::size_t k = 0; k < 4; ++k)
                    w[k] = sat[y1 * stride + x1][k] - sat[y0 * stride + x1][k] - sat[y1 * stride + x0][k] +
                           sat[y0 * stride + x0][k];
                if (w[3] < 0.5 * capacity)
                    continue;
                windows.push_back({w[0], w[1], w[2], w[3], std::uint32_t(std::size_t(by) * std::size_t(cols) + std::size_t(bx))});
            }
        }
    }
    Plane cam = out.plane.towardsCamera();
    const std::size_t locked = std::min<std::size_t>(2, perpendicularTo.size());
    if (locked > 0) {
        // Held perpendicular to plumb walls: through the same point under the centroid.
        const Eigen::Vector3d held = perpendicularToWalls(cam.normal, perpendicularTo);
        if (!held.allFinite())
            return out; // parallel or degenerate walls (perpendicularToWalls): left as given
        const Eigen::Vector3d c = all.centroid(), onPlane = c - cam.distance(c) * cam.normal;
        cam.normal = held;
        cam.d = -cam.normal.dot(onPlane);
        cam = cam.towardsCamera();
    }
    // Perpendicular noise of one point: sigmaRel * range * cos(incidence) = sigmaRel * |n . p|.
    const double sigma = sigmaRel * std::abs(cam.normal.dot(all.centroid()));
    // A window's mean signed distance to a plane, and its noise.
    auto meanTo = [](const Plane& pl, const Window& w) {
        return (pl.normal.x() * w.sx + pl.normal.y() * w.sy + pl.normal.z() * w.sz) / w.n + pl.d;
    };
    auto noiseOf = [sigma](const Window& w) { return sigma / std::sqrt(w.n); };
    // 1. The camera-side envelope of the window means: a quantile regression (kEnvelopeQuantile)
    // of their heights over the initial plane, by iteratively reweighted least squares (with
    // no tilt to fit, the weighted quantile of the heights itself). MPI
    // only pushes windows to the far side, so the true floor lies along the envelope; unlike
    // a rejection loop, the envelope has to follow the least disturbed windows over the
    // whole floor (its first moments balance), so it cannot anneal into a strip and tilt.
    // Windows overlap: every other one (every third on a megapixel grid) is enough for it.
    // The tilts the envelope may take: about both axes in the plane, only about the wall's
    // normal (e1 runs along the wall, e2 = the wall's normal stays locked), or none.
    const Eigen::Vector3d n0 = cam.normal;
    const Eigen::Vector3d e1 = locked == 1 ? n0.cross(perpendicularTo[0]).normalized() : n0.unitOrthogonal();
    const Eigen::Vector3d e2 = n0.cross(e1);
    struct Height {
        double h, u, v, n;
    };
    std::vector<Height> heights;
    const int step = std::max(1, (windowBlocks + 1) / 2);
    heights.reserve(windows.size());
    for (const Window& w : windows) {
        const std::uint32_t bx = w.cell % std::uint32_t(cols), by = w.cell / std::uint32_t(cols);
        if (bx % std::uint32_t(step) || by % std::uint32_t(step))
            continue;
        const Eigen::Vector3d m = Eigen::Vector3d(w.sx, w.sy, w.sz) / w.n;
        heights.push_back({n0.dot(m) + cam.d, e1.dot(m), e2.dot(m), w.n});
    }
    if (heights.size() < 3)
        return out;
    double uvExtent = 0; // the floor's reach in the plane: converts a tilt change into metres
    for (const Height& q : heights)
        uvExtent = std::max(uvExtent, std::max(std::abs(q.u), std::abs(q.v)));
    Eigen::Vector3d beta = Eigen::Vector3d::Zero(); // height = a + b u + c v
    const double floorR = std::max(1e-9, 0.05 * sigma / std::sqrt(capacity)); // IRLS guard: noise / 20
    if (locked >= 2) {
        // Only the offset: the weighted quantile of the heights itself. (Reweighting would
        // pin the envelope to whichever window it first meets: one 2.7 mm below the top
        // windows of a level room, 5.9 mm of floor.)
        std::sort(heights.begin(), heights.end(), [](const Height& a, const Height& b) { return a.h < b.h; });
        double total = 0, below = 0;
        for (const Height& q : heights)
            total += q.n;
        for (const Height& q : heights) {
            below += q.n;
            beta[0] = q.h;
            if (below >= kEnvelopeQuantile * total)
                break;
        }
    }
    const int reweightRounds = locked >= 2 ? 0 : 40; // the quantile above is exact
    for (int it = 0; it < reweightRounds; ++it) {
        double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0, b0 = 0, b1 = 0, b2 = 0;
        for (const Height& q : heights) {
            double weight = q.n;
            if (it > 0) {
                const double r = q.h - beta[0] - beta[1] * q.u - beta[2] * q.v;
                weight *= (r > 0 ? kEnvelopeQuantile : 1.0 - kEnvelopeQuantile) / std::max(std::abs(r), floorR);
            }
            const double wu = weight * q.u, wv = weight * q.v;
            a00 += weight, a01 += wu, a02 += wv, a11 += wu * q.u, a12 += wu * q.v, a22 += wv * q.v;
            b0 += weight * q.h, b1 += wu * q.h, b2 += wv * q.h;
        }
        Eigen::Matrix3d A;
        A << a00, a01, a02, a01, a11, a12, a02, a12, a22;
        Eigen::Vector3d rhs(b0, b1, b2);
        for (std::size_t k = 3 - locked; k < 3; ++k) { // locked tilts stay 0
            A.row(Eigen::Index(k)).setZero();
            A.col(Eigen::Index(k)).setZero();
            A(Eigen::Index(k), Eigen::Index(k)) = 1;
            rhs[Eigen::Index(k)] = 0;
        }
        const Eigen::Vector3d next = A.ldlt().solve(rhs);
        if (!next.allFinite())
            break;
        // Converged when no window height moves by more than a micrometre.
        const double change = std::abs(next[0] - beta[0]) + std::abs(next[1] - beta[1]) * uvExtent +
                              std::abs(next[2] - beta[2]) * uvExtent;
        beta = next;
        if (change < 1e-6)
            break;
    }
    Plane envelope;
    {
        const Eigen::Vector3d n = n0 - beta[1] * e1 - beta[2] * e2;
        const double len = n.norm();
        envelope.normal = n / len;
        envelope.d = (cam.d - beta[0]) / len;
    }
    if (!envelope.normal.allFinite() || !std::isfinite(envelope.d))
        return out;
    // 2. The plane: least squares on the cells whose window mean lies on the envelope (within
    // rejectSigma noise units on the far side, 4 on the camera side), so that the sensor noise
    // of the fit is untruncated and unbiased.
    Moments kept;
    for (const Window& w : windows) {
        const double mean = meanTo(envelope, w), noise = noiseOf(w);
        if (mean >= -rejectSigma * noise && mean <= 4.0 * noise)
            kept.add(g.cell(w.cell));
    }
    out.rounds = 1;
    out.keptPoints = std::size_t(kept.count());
    Plane fitted;
    const bool enough = kept.count() >= double(std::max<std::size_t>(3, minKept)) &&
                        (locked == 0 ? kept.plane(cam, fitted) : kept.heldPlane(n0, locked == 1 ? &e1 : nullptr, fitted));
    out.plane = enough ? fitted : envelope;
    // How much of the floor multipath displaces beyond the noise, seen from the final plane.
    const Plane fin = out.plane.towardsCamera();
    double displaced = 0, total = 0;
    for (const Window& w : windows) {
        total += w.n;
        displaced += meanTo(fin, w) < -kDisplacedNoiseUnits * noiseOf(w) ? w.n : 0.0;
    }
    out.displacedShare = total > 0 ? displaced / total : 0.0;
    return out;
}

std::size_t dropRisingColumns(const PointSet& pts, const Plane& floor, RawVector<std::uint32_t>& kept,
                              double sigmaHeight, double riseSigma)
{
    const std::size_t w = std::size_t(std::max(0, pts.width)), h = std::size_t(std::max(0, pts.height));
    if (kept.empty() || w == 0 || h < 5 || !(sigmaHeight > 0))
        return 0;
    // Heights above the floor of every valid pixel (NaN elsewhere): the feet's columns go on
    // into walls and box sides, which are not in the floor's band.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    // Reused buffers: a frame's worth of fresh pages costs more than the passes.
    thread_local RawVector<float> height, padRow;
    thread_local RawVector<std::uint8_t> rises;
    height.resize(w * h);
    padRow.assign(w, nan);
    rises.resize(w * h);
    const Plane f = floor.towardsCamera();
    const float nx = float(f.normal.x()), ny = float(f.normal.y()), nz = float(f.normal.z()), nd = float(f.d);
    const float *X = pts.x.data(), *Y = pts.y.data(), *Z = pts.z.data();
    const std::uint32_t* P = pts.pixel.data();
    float* H = height.data();
    std::fill(H, H + w * h, nan);
    for (std::size_t i = 0; i < pts.size(); ++i)
        H[P[i]] = nx * X[i] + ny * Y[i] + nz * Z[i] + nd;
    // Every pixel, row by row (contiguous, so the compiler vectorizes it): the least-squares
    // slope up the column from the heights 2 rows up to 2 rows down (x = 2 .. -2), as
    // S = sum (x - mean x) y against its noise sigma sqrt(sum (x - mean x)^2): over all five,
    // 2 (y2 - y-2) + (y1 - y-1), noise sqrt(10) sigma; with the farthest row up or down
    // missing (an image border, a hole) over four, noise sqrt(5) sigma; with both rows on one
    // side missing over three, noise sqrt(2) sigma. A NaN (no depth) fails every comparison.
    const float limit = float(riseSigma * sigmaHeight);
    const float l5 = limit * std::sqrt(10.f), l4 = limit * std::sqrt(5.f), l3 = limit * std::sqrt(2.f);
    for (std::size_t v = 0; v < h; ++v) {
        const float* a2 = v >= 2 ? H + (v - 2) * w : padRow.data();
        const float* a1 = v >= 1 ? H + (v - 1) * w : padRow.data();
        const float* a0 = H + v * w;
        const float* b1 = v + 1 < h ? H + (v + 1) * w : padRow.data();
        const float* b2 = v + 2 < h ? H + (v + 2) * w : padRow.data();
        std::uint8_t* out = rises.data() + v * w;
        for (std::size_t u = 0; u < w; ++u) {
            const float y2 = a2[u], y1 = a1[u], y0 = a0[u], ym1 = b1[u], ym2 = b2[u];
            const bool full = 2 * (y2 - ym2) + (y1 - ym1) > l5;
            const bool up1 = (y2 != y2) & (1.5f * (y1 - ym2) + 0.5f * (y0 - ym1) > l4);
            const bool up2 = (y1 != y1) & (y0 - ym2 > l3);
            const bool down1 = (ym2 != ym2) & (1.5f * (y2 - ym1) + 0.5f * (y1 - y0) > l4);
            const bool down2 = (ym1 != ym1) & (y2 - y0 > l3);
            out[u] = std::uint8_t(full | up1 | up2 | down1 | down2);
        }
    }
    const std::uint8_t* R = rises.data();
    std::size_t out = 0;
    for (std::size_t k = 0; k < kept.size(); ++k) { // branch-free, as the bands
        const std::uint32_t i = kept[k];
        kept[out] = i;
        out += std::size_t(!R[P[i]]);
    }
    const std::size_t dropped = kept.size() - out;
    kept.resize(out);
    return dropped;
}

std::size_t keepComponentsWithSeeds(cv::Mat& mask, const PointSet& pts,
                                    const std::vector<std::uint32_t>& seeds, double minFraction)
{
    cv::Mat labels;
    const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
    if (n <= 1)
        return 0;
    const int* L = labels.ptr<int>(0);
    std::vector<std::size_t> seedCount(std::size_t(n), 0);
    std::size_t totalSeeds = 0;
    for (std::uint32_t i : seeds) {
        const int l = L[pts.pixel[i]];
        if (l > 0) {
            ++seedCount[std::size_t(l)];
            ++totalSeeds;
        }
    }
    const double need = std::max(1.0, minFraction * double(totalSeeds));
    std::vector<std::uint8_t> drop(std::size_t(n), 0);
    bool any = false;
    for (int l = 1; l < n; ++l)
        if (double(seedCount[std::size_t(l)]) < need)
            drop[std::size_t(l)] = 1, any = true;
    if (!any)
        return 0;
    std::size_t removed = 0;
    std::uint8_t* M = mask.ptr<std::uint8_t>(0);
    const std::size_t total = mask.total();
    for (std::size_t i = 0; i < total; ++i)
        if (drop[std::size_t(L[i])]) {
            M[i] = 0;
            ++removed;
        }
    return removed;
}

} // namespace tofmpi
