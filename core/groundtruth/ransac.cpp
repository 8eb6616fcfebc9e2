#include "groundtruth/ransac.h"

#include <algorithm>
#include <cmath>

namespace tofmpi {

namespace {
std::uint64_t splitmix(std::uint64_t& x)
{
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

struct Hypothesis {
    Plane plane;
    std::size_t score = 0;
};

int adaptiveIterations(double inlierRatio, double probability, int cap)
{
    const double w3 = inlierRatio * inlierRatio * inlierRatio;
    if (w3 <= 0)
        return cap;
    if (w3 >= 1)
        return 1;
    const double n = std::log(1.0 - probability) / std::log(1.0 - w3);
    return int(std::min<double>(cap, std::ceil(std::max(1.0, n))));
}
} // namespace

Rng64::Rng64(std::uint64_t seed)
{
    std::uint64_t x = seed;
    s0_ = splitmix(x);
    s1_ = splitmix(x);
    if (s0_ == 0 && s1_ == 0)
        s1_ = 1;
}

std::uint64_t Rng64::next()
{
    std::uint64_t a = s0_;
    const std::uint64_t b = s1_;
    s0_ = b;
    a ^= a << 23;
    s1_ = a ^ b ^ (a >> 17) ^ (b >> 26);
    return s1_ + b;
}

RansacOutcome ransacPlane(const PointSet& pts, const RansacSettings& s)
{
    RansacOutcome out;
    const std::size_t n = pts.size();
    const std::uint32_t* among = s.sampleFrom ? s.sampleFrom->data() : nullptr;
    const std::size_t pool = among ? s.sampleFrom->size() : n;
    auto draw = [&](Rng64& g) { return among ? std::size_t(among[g.below(pool)]) : std::size_t(g.below(n)); };
    if (n < 3 || pool < 3)
        return out;
    Rng64 rng(s.seed);
    const Eigen::Vector3d axis = s.axis.normalized();
    const bool constrained = s.maxAngleDeg < 90;
    const double minCos = std::cos(s.maxAngleDeg * M_PI / 180.0);
    const float t = float(s.threshold);

    // Scoring subsample (with replacement; deterministic).
    const std::size_t m = std::min(pool, std::max<std::size_t>(64, s.scoreSamples));
    std::vector<float> sx(m), sy(m), sz(m);
    for (std::size_t k = 0; k < m; ++k) {
        const std::size_t i = m == pool ? (among ? std::size_t(among[k]) : k) : draw(rng);
        sx[k] = pts.x[i];
        sy[k] = pts.y[i];
        sz[k] = pts.z[i];
    }

    std::vector<Hypothesis> top; // best first, distinct planes
    const int verify = std::max(1, s.verifyTop);
    int needed = std::max(1, s.maxIterations);
    int valid = 0, drawn = 0;
    const int maxDraws = std::max(1, s.maxIterations) * 20;
    while (valid < needed && drawn < maxDraws) {
        if (s.cancelled && (drawn & 255) == 0 && s.cancelled())
            throw Cancelled();
        ++drawn;
        const std::size_t a = draw(rng), b = draw(rng), c = draw(rng);
        if (a == b || b == c || a == c)
            continue;
        Plane h;
        if (!Plane::fromPoints(pts.point(a), pts.point(b), pts.point(c), h))
            continue;
        if (constrained && std::abs(h.normal.dot(axis)) < minCos)
            continue;
        ++valid;
        const std::size_t score = countWithin(sx.data(), sy.data(), sz.data(), m, h, t);
        if (top.size() < std::size_t(verify) || score > top.back().score) {
            top.push_back({h, score});
            std::sort(top.begin(), top.end(),
                      [](const Hypothesis& l, const Hypothesis& r) { return l.score > r.score; });
            if (top.size() > std::size_t(verify))
                top.pop_back();
            needed = std::min(needed, adaptiveIterations(double(top.front().score) / double(m),
                                                         s.probability, s.maxIterations));
        }
    }
    out.iterations = valid;
    if (top.empty() || top.front().score == 0)
        return out;

    // Verify the best hypotheses on every point (or on an even sample of at most 64k of the
    // points they were drawn from).
    std::vector<float> vx, vy, vz;
    if (among) {
        const std::size_t step = std::max<std::size_t>(1, pool / 65536);
        for (std::size_t k = 0; k < pool; k += step) {
            vx.push_back(pts.x[among[k]]);
            vy.push_back(pts.y[among[k]]);
            vz.push_back(pts.z[among[k]]);
        }
    }
    const float* VX = among ? vx.data() : pts.x.data();
    const float* VY = among ? vy.data() : pts.y.data();
    const float* VZ = among ? vz.data() : pts.z.data();
    const std::size_t vn = among ? vx.size() : n;
    std::size_t bestCount = 0;
    Plane best;
    for (const Hypothesis& h : top) {
        const std::size_t c = countWithin(VX, VY, VZ, vn, h.plane, t);
        if (c > bestCount) {
            bestCount = c;
            best = h.plane;
        }
    }
    if (bestCount < 3)
        return out;
    if (!s.inliersWanted && s.refineRounds <= 0) {
        out.plane = best;
        out.found = true;
        return out;
    }
    out.inliers = planeInliers(pts, best, s.threshold);
    // Least squares on the inliers, then recount; keep a refinement only if it still
    // satisfies the angle constraint (the check PCL's optimizeCoefficients can miss).
    for (int r = 0; r < s.refineRounds; ++r) {
        Plane refined;
        if (!fitPlaneLeastSquares(pts, out.inliers, best, refined))
            break;
        if (constrained && std::abs(refined.normal.dot(axis)) < minCos)
            break;
        auto inl = planeInliers(pts, refined, s.threshold);
        if (inl.size() < 3)
            break;
        best = refined;
        out.inliers = std::move(inl);
    }
    out.plane = best;
    out.found = true;
    return out;
}

} // namespace tofmpi
