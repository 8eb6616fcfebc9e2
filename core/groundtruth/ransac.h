#pragma once
/// @file ransac.h
/// Fast, seeded plane RANSAC with an optional perpendicular-plane constraint (normal within
/// maxAngle of +-axis, the model of PCL's SampleConsensusModelPerpendicularPlane).
///
/// Speed: hypotheses from three random points are scored on a fixed random subsample of the
/// candidates (a few thousand points, kept in cache), the iteration count adapts to the best
/// inlier ratio seen (stop once the success probability is reached), and only the best few
/// hypotheses are verified on every point. The winner is refined by least squares on its
/// inliers and the inliers recounted (as PCL's SACSegmentation does with optimizeCoefficients).

#include "common/cancel.h"
#include "groundtruth/plane.h"

#include <cstdint>
#include <vector>

namespace tofmpi {

struct RansacSettings {
    double threshold = 0.02;           ///< inlier distance, metres (> 0)
    double maxAngleDeg = 90;           ///< normal within this of +-axis; >= 90 disables it
    Eigen::Vector3d axis{0, 1, 0};
    int maxIterations = 1000;          ///< hypotheses at most
    double probability = 0.99;         ///< stop when a better model is this unlikely
    std::uint64_t seed = 1;
    std::size_t scoreSamples = 4096;   ///< candidates used to score hypotheses
    int verifyTop = 3;                 ///< best hypotheses verified on all candidates
    int refineRounds = 1;              ///< least squares + recount rounds (0 = none)
    CancelCheck cancelled;             ///< polled every 256 hypotheses: true throws Cancelled
    /// When set: hypotheses are drawn, scored and verified (on an even sample of at most 64k)
    /// among these points only (the floor-like points near the estimated floor, so that a desk's
    /// plane is never a hypothesis), while the winner's inliers are still counted on every point.
    const RawVector<std::uint32_t>* sampleFrom = nullptr;
    /// False: the winner's inliers are not listed (RansacOutcome::inliers stays empty) when
    /// no refinement round needs them; the caller counts them itself.
    bool inliersWanted = true;
};

struct RansacOutcome {
    bool found = false;
    Plane plane;
    std::vector<std::uint32_t> inliers; ///< indices into the point set
    int iterations = 0;                 ///< hypotheses drawn (valid ones)
};

/// Fits a plane to `pts` (all points). Deterministic in settings.seed.
RansacOutcome ransacPlane(const PointSet& pts, const RansacSettings& settings);

/// Small, fast, seedable generator (splitmix64 seeded xorshift128+).
class Rng64 {
public:
    explicit Rng64(std::uint64_t seed);
    std::uint64_t next();
    /// Uniform integer in [0, n).
    std::uint64_t below(std::uint64_t n) { return next() % n; }
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }

private:
    std::uint64_t s0_, s1_;
};

} // namespace tofmpi
