#include "groundtruth/physical_gt.h"

#include "common/error.h"
#include "geometry/cloud.h"
#include "groundtruth/physical_scene.h"
#include "groundtruth/rectify.h"
#include "groundtruth/robust.h"
#include "synth/physical.h"

#include <Eigen/Eigenvalues>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tofmpi {

namespace {

constexpr int kBinTarget = 107;     ///< bins across the frame (f = 3 at 320, 6 at 640)
constexpr int kMaxIterations = 8;
constexpr double kMaxScale = 1.5;   ///< albedo of the brightest surface at most
constexpr double kSettledM = 0.003; ///< floor bias change (75th percentile) that ends the iteration

/// The bias along the ray at scale s of a bin or pixel with sums n and m.
inline double biasAt(double s, double n, double m)
{
    return s * n / (1 + s * m);
}

/// The plane of the located floor: within 10 deg and 0.3 m of `guess`, the most bins.
int pickFloor(const Scene& s, const Plane& guess)
{
    std::vector<std::size_t> bins(s.planes.size(), 0);
    for (const int l : s.label)
        if (l >= 0)
            ++bins[std::size_t(l)];
    int best = -1;
    for (std::size_t k = 0; k < s.planes.size(); ++k)
        if (Plane::angleBetweenDeg(s.planes[k], guess) < 10 && std::abs(s.planes[k].d - guess.d) < 0.3 &&
            s.planes[k].normal.dot(guess.normal) > 0 && (best < 0 || bins[k] > bins[std::size_t(best)]))
            best = int(k);
    return best;
}

/// Each plane's albedo up to one scale: AB r^2 / cos / (1 + s m) over its bins.
void estimateAlbedos(const BinGrid& g, Scene& s, double scale, const std::vector<float>& m)
{
    std::vector<std::vector<double>> rho(s.planes.size());
    for (std::size_t b = 0; b < g.size(); ++b) {
        const int k = s.label[b];
        if (k < 0 || !(g.ab[b] > 0))
            continue;
        const Plane& p = s.planes[std::size_t(k)];
        const double t = rayToPlane(g.dir[b], p);
        const double cosine = std::abs(p.normal.dot(g.dir[b].cast<double>()));
        if (t > 0 && cosine > 0.2)
            rho[std::size_t(k)].push_back(double(g.ab[b]) * t * t / cosine / (1 + scale * double(m[b])));
    }
    s.albedo.assign(s.planes.size(), 0);
    s.spread.assign(s.planes.size(), 0);
    double brightest = 0;
    std::vector<double> known;
    std::size_t labelled = 0;
    for (const int l : s.label)
        labelled += l >= 0 ? 1 : 0;
    for (std::size_t k = 0; k < s.planes.size(); ++k)
        if (rho[k].size() >= 5) {
            s.albedo[k] = medianOf(rho[k]);
            s.spread[k] = s.albedo[k] > 0 ? (quantileOf(rho[k], 0.75) - quantileOf(rho[k], 0.25)) / s.albedo[k] : 0;
            if (double(rho[k].size()) >= 0.02 * double(labelled))
                brightest = std::max(brightest, s.albedo[k]); // small surfaces do not set the scale
            known.push_back(s.albedo[k]);
        }
    const double typical = known.empty() ? 1.0 : medianOf(known);
    for (std::size_t k = 0; k < s.planes.size(); ++k) {
        if (!(s.albedo[k] > 0))
            s.albedo[k] = typical; // a surface without usable AB: the typical one
        s.albedo[k] = brightest > 0 ? std::min(1.5, s.albedo[k] / brightest) : 1.0;
    }
}

/// n and m of every bin at scale 1 (the simulator's transport on the scene's planes).
/// A frame of the room: z the floor's normal (up), x along the largest wall's normal.
Eigen::Matrix3d roomFrame(const Scene& s, const std::vector<std::size_t>& bins)
{
    const Eigen::Vector3d z = s.planes[std::size_t(s.floor)].normal;
    Eigen::Vector3d x = z.unitOrthogonal();
    std::size_t most = 0;
    for (std::size_t k = 0; k < s.planes.size(); ++k) {
        const Eigen::Vector3d n = s.planes[k].normal;
        if (int(k) != s.floor && std::abs(n.dot(z)) < std::sin(20 * M_PI / 180) && bins[k] > most) {
            most = bins[k];
            x = (n - n.dot(z) * z).normalized();
        }
    }
    Eigen::Matrix3d R;
    R.row(0) = x.transpose();
    R.row(1) = z.cross(x).transpose();
    R.row(2) = z.transpose();
    return R;
}

/// Occluders in the room frame: behind each smaller surface facing along an axis of the room
/// (the faces of boxes and furniture), a slab 10 cm deep over its extent. A one-bounce path
/// between two lit points that crosses it goes through the object behind the face. (Behind a
/// room's wall nothing is lit, so walls need none; the floor has none.)
std::vector<SynthBox> occluders(const BinGrid& g, const Scene& s, const Eigen::Matrix3d& R,
                                const std::vector<std::size_t>& bins, std::size_t labelled)
{
    std::vector<SynthBox> out;
    const double floorZ = -s.planes[std::size_t(s.floor)].d; // the floor in the room frame (camera at 0)
    for (std::size_t k = 0; k < s.planes.size(); ++k) {
        if (int(k) == s.floor || bins[k] < 4 || double(bins[k]) > 0.15 * double(labelled))
            continue;
        const Eigen::Vector3d n = R * s.planes[k].normal;
        int axis = 0;
        n.cwiseAbs().maxCoeff(&axis);
        if (std::abs(n[axis]) < std::cos(10 * M_PI / 180))
            continue; // not along an axis of the room: not an axis-aligned slab
        // The face's largest connected piece, its extent between the 5th and 95th percentiles.
        cv::Mat mask(g.height, g.width, CV_8UC1);
        for (std::size_t b = 0; b < g.size(); ++b)
            mask.at<std::uint8_t>(int(b)) = s.label[b] == int(k) ? 255 : 0;
        cv::Mat comp, stats, centroids;
        const int pieces = cv::connectedComponentsWithStats(mask, comp, stats, centroids, 4, CV_32S);
        int largest = 0;
        for (int c = 1; c < pieces; ++c)
            if (largest == 0 || stats.at<int>(c, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA))
                largest = c;
        std::vector<double> coords[3];
        double face = 0;
        std::size_t count = 0;
        for (std::size_t b = 0; b < g.size(); ++b) {
            if (largest == 0 || comp.at<int>(int(b)) != largest)
                continue;
            const double t = rayToPlane(g.dir[b], s.planes[k]);
            if (!(t > 0))
                continue;
            const Eigen::Vector3d q = R * (g.dir[b].cast<double>() * t);
            for (int a = 0; a < 3; ++a)
                coords[a].push_back(q[a]);
            face += q[axis];
            ++count;
        }
        if (count < 4)
            continue;
        Eigen::Vector3d lo, hi;
        for (int a = 0; a < 3; ++a) {
            lo[a] = quantileOf(coords[a], 0.05);
            hi[a] = quantileOf(coords[a], 0.95);
        }
        face /= double(count);
        // Behind the face: away from the camera, against its normal (which faces the camera).
        const double sign = n[axis] > 0 ? -1.0 : 1.0;
        lo[axis] = std::min(face + sign * 0.003, face + sign * 0.10);
        hi[axis] = std::max(face + sign * 0.003, face + sign * 0.10);
        if (hi.z() < floorZ + 0.02)
            continue; // at the floor (a piece of it): nothing lit below
        lo.z() = std::max(lo.z(), floorZ);
        out.push_back({lo, hi});
    }
    // The slabs of one object's faces (they touch) are one box.
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t a = 0; a < out.size() && !merged; ++a)
            for (std::size_t b = a + 1; b < out.size() && !merged; ++b)
                if (((out[a].lo.array() - 0.05) <= out[b].hi.array()).all() &&
                    ((out[b].lo.array() - 0.05) <= out[a].hi.array()).all()) {
                    out[a].lo = out[a].lo.cwiseMin(out[b].lo);
                    out[a].hi = out[a].hi.cwiseMax(out[b].hi);
                    out.erase(out.begin() + long(b));
                    merged = true;
                }
    }
    return out;
}

void transport(const BinGrid& g, const Scene& s, std::vector<float>& n, std::vector<float>& m,
               std::vector<std::uint8_t>& ok)
{
    std::vector<std::size_t> bins(s.planes.size(), 0);
    std::size_t labelled = 0;
    for (const int l : s.label)
        if (l >= 0) {
            ++bins[std::size_t(l)];
            ++labelled;
        }
    const Eigen::Matrix3d R = roomFrame(s, bins);
    SurfaceHits hits;
    hits.allocate(g.width, g.height);
    std::vector<double> t(g.size(), 0);
    for (std::size_t b = 0; b < g.size(); ++b) {
        const int k = s.label[b];
        if (k < 0)
            continue;
        const Plane& p = s.planes[std::size_t(k)];
        t[b] = rayToPlane(g.dir[b], p);
        if (!(t[b] > 0))
            continue;
        hits.point[b] = (R * (g.dir[b].cast<double>() * t[b])).cast<float>();
        hits.normal[b] = (R * p.normal).cast<float>();
        hits.albedo[b] = float(s.albedo[std::size_t(k)]);
        hits.solidAngle[b] = g.omega[b];
        hits.surface[b] = std::uint16_t(k + 1);
    }
    PhysicalMpiParams mp;
    mp.patchStep = 4;
    mp.receiverStep = 2;
    mp.pulseNs = 0;
    const std::vector<SynthBox> occ = occluders(g, s, R, bins, labelled);
    const PhysicalReturn ret = simulatePhysicalReturn(hits, Eigen::Vector3d::Zero(), occ, mp);
    n.assign(g.size(), 0.f);
    m.assign(g.size(), 0.f);
    ok.assign(g.size(), 0);
    for (std::size_t b = 0; b < g.size(); ++b) {
        const double range = ret.rangeM.at<float>(int(b));
        if (!(hits.solidAngle[b] > 0) || !(range > 0))
            continue;
        const double mm = ret.indirect.at<float>(int(b));
        m[b] = float(mm);
        n[b] = float((range - t[b]) * (1 + mm));
        ok[b] = 1;
    }
}

/// The scale of a round: from the AB image (each large surface's AB r^2 / cos is its albedo
/// times 1 + s m: a regression on m), and, as a check, the one of the flattest corrected surfaces.
struct ScaleFit {
    double scale = 0;       ///< used
    double photometric = 0; ///< from the AB image (0: unknown)
    double flattest = 0;    ///< the flattest over the whole range [0, kMaxScale] (when asked)
};

/// `check`: also the flattest scale over the whole range (the last round's check).
ScaleFit fitScale(const BinGrid& g, const Scene& s, const std::vector<float>& n, const std::vector<float>& m,
                  const std::vector<std::uint8_t>& ok, bool check)
{
    // The bins inside a surface (mixed bins at its edges are left out).
    std::vector<std::uint32_t> use;
    const int w = g.width, h = g.height;
    for (int v = 1; v + 1 < h; ++v)
        for (int u = 1; u + 1 < w; ++u) {
            const std::size_t b = std::size_t(v) * std::size_t(w) + std::size_t(u);
            const int k = s.label[b];
            if (k < 0 || !ok[b] || !(g.range[b] > 0))
                continue;
            bool inside = true;
            for (int dv = -1; dv <= 1 && inside; ++dv)
                for (int du = -1; du <= 1; ++du)
                    inside = inside && s.label[b + std::size_t(dv * w + du)] == k;
            if (inside)
                use.push_back(std::uint32_t(b));
        }
    ScaleFit fit;
    // 1. Photometric: per surface with at least 5% of the bins, y = alpha (1 + s m) by least
    //    squares; the surfaces' estimates weighted by their precision (1 / standard error^2:
    //    a surface whose indirect share barely varies says little).
    {
        const std::size_t K = s.planes.size();
        std::vector<std::array<double, 6>> acc(K, {0, 0, 0, 0, 0, 0});
        for (const std::uint32_t b : use) {
            const Plane& p = s.planes[std::size_t(s.label[b])];
            const double t = rayToPlane(g.dir[b], p), c = std::abs(p.normal.dot(g.dir[b].cast<double>()));
            if (!(g.ab[b] > 0) || c < 0.2 || !(t > 0))
                continue;
            const double y = double(g.ab[b]) * t * t / c, x = m[b];
            auto& a = acc[std::size_t(s.label[b])];
            a[0] += 1, a[1] += x, a[2] += x * x, a[3] += y, a[4] += x * y, a[5] += y * y;
        }
        double sum = 0, weight = 0;
        for (const auto& a : acc) {
            const double n0 = a[0];
            if (n0 < std::max(10.0, 0.05 * double(use.size())))
                continue;
            const double sxx = a[2] - a[1] * a[1] / n0, sxy = a[4] - a[1] * a[3] / n0, syy = a[5] - a[3] * a[3] / n0;
            if (!(sxx > 1e-12 * n0))
                continue;
            const double beta = sxy / sxx, alpha = (a[3] - beta * a[1]) / n0;
            const double rss = std::max(0.0, syy - beta * sxy), se = std::sqrt(rss / (n0 - 2) / sxx) / alpha;
            if (alpha > 0 && std::isfinite(beta / alpha) && se > 0 && std::isfinite(se)) {
                sum += beta / alpha / (se * se);
                weight += 1 / (se * se);
            }
        }
        if (weight > 0)
            fit.photometric = std::clamp(sum / weight, 0.0, kMaxScale);
    }
    // 2. Robust flatness: squared distances to each surface's least-squares plane, capped at
    //    (3 x its median distance at the starting scale)^2 so that a few mislabelled bins do
    //    not decide.
    std::vector<double> rr(use.size()), cap(s.planes.size(), 1e9);
    auto objective = [&](double sc, bool setCaps) {
        std::vector<Moments> mo(s.planes.size());
        for (std::size_t j = 0; j < use.size(); ++j) {
            const std::uint32_t b = use[j];
            rr[j] = double(g.range[b]) - biasAt(sc, n[b], m[b]);
            const Eigen::Vector3f& d = g.dir[b];
            mo[std::size_t(s.label[b])].add(d.x() * rr[j], d.y() * rr[j], d.z() * rr[j]);
        }
        std::vector<Plane> fitted(s.planes.size());
        std::vector<std::uint8_t> good(s.planes.size(), 0);
        for (std::size_t k = 0; k < s.planes.size(); ++k)
            good[k] = mo[k].count() >= 10 && mo[k].plane(s.planes[k], fitted[k]) ? 1 : 0;
        std::vector<std::vector<double>> dist(setCaps ? s.planes.size() : 0);
        double sum = 0;
        for (std::size_t j = 0; j < use.size(); ++j) {
            const std::size_t k = std::size_t(s.label[use[j]]);
            if (!good[k])
                continue;
            const double x = std::abs(fitted[k].distance(g.dir[use[j]].cast<double>() * rr[j]));
            if (setCaps)
                dist[k].push_back(x);
            sum += std::min(x, cap[k]) * std::min(x, cap[k]);
        }
        for (std::size_t k = 0; k < dist.size(); ++k)
            if (!dist[k].empty())
                cap[k] = 3 * std::max(1e-4, medianOf(dist[k]));
        return sum;
    };
    auto flattest = [&](double lo, double hi, int steps, bool refine) {
        double bestS = lo, bestF = objective(lo, false);
        for (int i = 1; i <= steps; ++i) {
            const double sc = lo + (hi - lo) * i / steps, fv = objective(sc, false);
            if (fv < bestF)
                bestF = fv, bestS = sc;
        }
        if (!refine)
            return bestS;
        // Golden section within a step of the best grid point.
        double a = std::max(lo, bestS - (hi - lo) / steps), b = std::min(hi, bestS + (hi - lo) / steps);
        const double phi = 0.5 * (std::sqrt(5.0) - 1);
        double c = b - phi * (b - a), d = a + phi * (b - a), fc = objective(c, false), fd = objective(d, false);
        for (int i = 0; i < 12; ++i) {
            if (fc < fd)
                b = d, d = c, fd = fc, c = b - phi * (b - a), fc = objective(c, false);
            else
                a = c, c = d, fc = fd, d = a + phi * (b - a), fd = objective(d, false);
        }
        const double mid = 0.5 * (a + b);
        return objective(mid, false) < bestF ? mid : bestS;
    };
    objective(fit.photometric, true);
    if (check)
        fit.flattest = flattest(0, kMaxScale, 15, false);
    // The AB image's scale is used: on the simulator's rooms it is within 3% of the truth,
    // where the flattest is off by -25% to +8% (the flatness of planes barely changes with the
    // scale: most of the bias is a tilt and an offset). The flattest is the fallback, and the
    // check (physical_gt.cpp warns when the two disagree).
    fit.scale = fit.photometric > 0 ? fit.photometric : flattest(0, kMaxScale, 15, true);
    return fit;
}

/// The per-pixel sums n, m of surface k at pixel (u, v): bilinear among the four bins around
/// it that belong to k (renormalised), else any bin of k next to the pixel's own; false if none.
bool sumsAt(const BinGrid& g, const Scene& s, const std::vector<float>& n, const std::vector<float>& m,
            const std::vector<std::uint8_t>& ok, int u, int v, int k, double& outN, double& outM)
{
    const double fu = (u + 0.5) / g.f - 0.5, fv = (v + 0.5) / g.f - 0.5;
    const int u0 = std::clamp(int(std::floor(fu)), 0, g.width - 1), v0 = std::clamp(int(std::floor(fv)), 0, g.height - 1);
    const int u1 = std::min(u0 + 1, g.width - 1), v1 = std::min(v0 + 1, g.height - 1);
    const double au = std::clamp(fu - u0, 0.0, 1.0), av = std::clamp(fv - v0, 0.0, 1.0);
    double wsum = 0, sn = 0, sm = 0;
    const int us[2] = {u0, u1}, vs[2] = {v0, v1};
    for (int c = 0; c < 4; ++c) {
        const std::size_t b = std::size_t(vs[c >> 1]) * std::size_t(g.width) + std::size_t(us[c & 1]);
        const double wc = ((c & 1) ? au : 1 - au) * ((c >> 1) ? av : 1 - av);
        if (wc > 0 && ok[b] && s.label[b] == k) {
            wsum += wc;
            sn += wc * n[b];
            sm += wc * m[b];
        }
    }
    if (wsum > 1e-6) {
        outN = sn / wsum;
        outM = sm / wsum;
        return true;
    }
    const int bu = std::min(u / g.f, g.width - 1), bv = std::min(v / g.f, g.height - 1);
    for (int r = 0; r <= 1; ++r)
        for (int dv = -r; dv <= r; ++dv)
            for (int du = -r; du <= r; ++du) {
                const int x = bu + du, y = bv + dv;
                if (x < 0 || y < 0 || x >= g.width || y >= g.height)
                    continue;
                const std::size_t b = std::size_t(y) * std::size_t(g.width) + std::size_t(x);
                if (ok[b] && s.label[b] == k) {
                    outN = n[b];
                    outM = m[b];
                    return true;
                }
            }
    return false;
}

} // namespace

GroundTruthResult computePhysicalGroundTruth(const Frame& frame, const GroundTruthParams& given,
                                             const CancelCheck& cancelled)
{
    auto checkpoint = [&cancelled] {
        if (cancelled && cancelled())
            throw Cancelled();
    };
    const auto t0 = std::chrono::steady_clock::now();
    given.validate();
    const std::string ctx = frameContext(frame);
    if (frame.depth.empty())
        throwInputError(ctx, "has no depth image");
    if (frame.ab.empty() || frame.ab.size() != frame.depth.size() || frame.ab.type() != CV_16UC1)
        throwInputError(ctx, "the physical ground-truth mode needs the frame's AB (active brightness) image, "
                             "which it lacks; use --mode robust");
    // 1. The floor located by the robust mode (its axis, checks and errors).
    GroundTruthParams robust = given;
    robust.mode = GtMode::Robust;
    GroundTruthResult r = computeGroundTruth(frame, robust, cancelled);
    r.params = given;
    const auto rays = rayTableFor(frame.camera);
    const PixelRays pr = pixelRays(*rays);
    const BinGrid g = makeBins(frame, pr, kBinTarget);
    const std::size_t nb = g.size();
    std::size_t validBins = 0;
    for (const float x : g.range)
        validBins += x > 0 ? 1 : 0;
    const std::size_t minSupport = std::max<std::size_t>(30, validBins / 250);

    // 2-5. Scene, albedos, transport and scale, repeated on the corrected points.
    std::vector<float> corrected = g.range, bias(nb, 0.f), n, m;
    std::vector<std::uint8_t> ok, valid(nb), wasOk(nb, 0);
    std::vector<Eigen::Vector3f> points(nb);
    Scene sc;
    Plane floorGuess = r.tight.plane;
    double scale = 0, change = 0, photometric = 0, previousScale = -1;
    bool converged = false;
    int rounds = 0;
    while (rounds < kMaxIterations) {
        checkpoint();
        for (std::size_t b = 0; b < nb; ++b) {
            points[b] = g.dir[b] * corrected[b];
            valid[b] = corrected[b] > 0 ? 1 : 0;
        }
        std::vector<int> support;
        const bool first = rounds == 0;
        sc.planes = findPlanes(points, valid, g.width, g.height, first ? 0.03 : 0.015, minSupport, 12,
                               given.seed, support);
        sc.label = assignBins(g, corrected, sc.planes, support, 2, first ? 0.05 : 0.04, first ? 0.3 : 0.06);
        sc.floor = pickFloor(sc, floorGuess);
        if (sc.floor < 0)
            throw NoFloorError(ctx + ": no floor: the physical mode found no surface near the located floor");
        estimateAlbedos(g, sc, scale, m.empty() ? std::vector<float>(nb, 0.f) : m);
        transport(g, sc, n, m, ok);
        const ScaleFit fitted = fitScale(g, sc, n, m, ok, false);
        // From the third round on the scale is averaged with the last one: it moves by a few
        // percent as the surfaces' edges do, and would keep the bias from settling.
        scale = rounds >= 2 ? 0.5 * (fitted.scale + previousScale) : fitted.scale;
        photometric = fitted.photometric;
        // The change: on the floor's bins modelled in both rounds, the 75th percentile of the
        // bias' change (a bin that changes surface jumps by its whole bias), with the scale's.
        std::vector<double> changes;
        for (std::size_t b = 0; b < nb; ++b) {
            const float next = ok[b] ? float(biasAt(scale, n[b], m[b])) : 0.f;
            if (ok[b] && wasOk[b] && sc.label[b] == sc.floor)
                changes.push_back(std::abs(double(next) - double(bias[b])));
            wasOk[b] = ok[b];
            bias[b] = next;
            corrected[b] = g.range[b] > 0 ? g.range[b] - next : 0.f;
        }
        change = changes.empty() ? 0.0 : quantileOf(changes, 0.75);
        const bool scaleSettled = std::abs(scale - previousScale) <= 0.02 * std::max(scale, 0.01);
        previousScale = scale;
        floorGuess = sc.planes[std::size_t(sc.floor)];
        ++rounds;
        if (rounds > 1 && change < kSettledM && scaleSettled) {
            converged = true;
            break;
        }
    }
    checkpoint();
    // The check: the scale of the flattest surfaces, on the last round's scene and transport.
    const double flattest = fitScale(g, sc, n, m, ok, true).flattest;

    // 6. Every pixel: its surface (the nearest, along its ray, of those of its bin and the bins
    //    around, after each one's bias), its bias and its corrected range.
    const int W = frame.width(), H = frame.height();
    const std::size_t np = std::size_t(W) * std::size_t(H);
    const std::vector<std::uint32_t> near = planesNear(sc.label, g.width, g.height, 1);
    std::vector<int> label(np, -1);
    std::vector<float> rangeRaw(np, 0.f), biasPx(np, 0.f);
    for (int v = 0; v < H; ++v)
        for (int u = 0; u < W; ++u) {
            const std::size_t i = std::size_t(v) * std::size_t(W) + std::size_t(u);
            const float depth = frame.depth.at<float>(v, u);
            if (!(depth > 0))
                continue;
            const double rm = depth * 1e-3 * pr.rangePerDepth[i];
            rangeRaw[i] = float(rm);
            const std::uint32_t bits = near[std::size_t(std::min(v / g.f, g.height - 1)) * std::size_t(g.width) +
                                            std::size_t(std::min(u / g.f, g.width - 1))];
            double best = 0.06;
            for (std::size_t k = 0; k < sc.planes.size() && k < 32; ++k) {
                double sn = 0, sm = 0;
                if (!(bits & (1u << k)) || !sumsAt(g, sc, n, m, ok, u, v, int(k), sn, sm))
                    continue;
                const double t = rayToPlane(pr.dir[i], sc.planes[k]);
                const double bk = biasAt(scale, sn, sm), e = std::abs(rm - bk - t);
                if (t > 0 && e <= best) {
                    best = e;
                    label[i] = int(k);
                    biasPx[i] = float(bk);
                }
            }
        }
    checkpoint();
    GroundTruthResult out = finishPhysical(frame, *rays, pr, sc, label, rangeRaw, biasPx, scale, rounds, converged,
                                           change, std::move(r), t0);
    out.mpi.scalePhotometric = photometric;
    out.mpi.scaleFlattest = flattest;
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(2);
    if (!(photometric > 0)) {
        os << "no surface is large enough to measure the multipath's scale in the AB image: the scale (" << scale
           << ") is the flattest alone";
        out.warnings.push_back(os.str());
    } else if (std::max(flattest, photometric) > 0.05 && std::abs(flattest - photometric) > 0.3 * photometric) {
        os << "the AB image (scale " << photometric << ") and the flatness of the corrected surfaces (" << flattest
           << ") disagree about the multipath's scale by more than 30%: the scene may not be what the model assumes "
              "(one bounce, Lambertian surfaces, a uniform source)";
        out.warnings.push_back(os.str());
    }
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

} // namespace tofmpi
