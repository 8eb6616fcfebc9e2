#pragma once
/// @file physical_scene.h
/// The scene of the physical ground-truth mode (physical_gt.h), on a working grid of bins: the
/// frame's rays, measured ranges and AB in f x f bins, the dominant planes found among the
/// bins' (corrected) points, and each bin's surface.

#include "groundtruth/groundtruth.h"
#include "groundtruth/plane.h"
#include "io/frame.h"

#include <chrono>

#include <Eigen/Core>

#include <cstdint>
#include <algorithm>
#include <utility>
#include <vector>

namespace tofmpi {

class RayTable;

/// The frame in bins of f x f pixels.
struct BinGrid {
    int f = 1, width = 0, height = 0;       ///< bin size and the grid's size
    std::vector<Eigen::Vector3f> dir;       ///< unit ray of the bin's centre
    std::vector<float> omega;               ///< solid angle of all its pixels (sr)
    std::vector<float> range;               ///< measured range (m), median of its valid pixels; 0: none
    std::vector<float> ab;                  ///< mean AB of its valid pixels; 0: none or saturated
    std::size_t size() const { return dir.size(); }
};

/// Per pixel of the frame: unit ray, solid angle, and range per depth unit (range = depth mm *
/// 1e-3 * rangePerDepth).
struct PixelRays {
    std::vector<Eigen::Vector3f> dir;
    std::vector<float> omega, rangePerDepth;
};

PixelRays pixelRays(const RayTable& rays);

/// Bins of about `targetWidth` across (f = round(width / targetWidth), at least 1). AB values
/// within 2% of the frame's largest are treated as saturated and left out.
BinGrid makeBins(const Frame& frame, const PixelRays& rays, int targetWidth);

/// The dominant planes among points (one per bin, `valid` ones): up to `maxPlanes` found one
/// after another by RANSAC (threshold `tau`, each with at least `minSupport` points), nearly
/// coplanar ones merged, each refitted by least squares. `support` gets each bin's plane or -1.
std::vector<Plane> findPlanes(const std::vector<Eigen::Vector3f>& points, const std::vector<std::uint8_t>& valid,
                              int width, int height, double tau, std::size_t minSupport, int maxPlanes,
                              std::uint64_t seed, std::vector<int>& support);

/// The q-th quantile (0..1) of `v` (0 when empty); its median at q = 0.5.
inline double quantileOf(std::vector<double> v, double q)
{
    if (v.empty())
        return 0;
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
}
inline double medianOf(std::vector<double> v) { return quantileOf(std::move(v), 0.5); }

/// Range along `dir` to the plane, or 0 when the ray does not meet it in front of the camera.
inline double rayToPlane(const Eigen::Vector3f& dir, const Plane& p)
{
    const double den = p.normal.dot(dir.cast<double>());
    if (!(std::abs(den) > 1e-9))
        return 0;
    const double t = -p.d / den;
    return t > 0 ? t : 0;
}

/// Each bin's surface: among the planes supported within `reach` bins of it, the one nearest
/// along its ray to its corrected range, if the range is within [t - below, t + above] of the
/// plane's t; then grown from bin to neighbouring bin within the same window (a floor bent by
/// multipath beyond its plane's threshold stays floor up to the wall). -1: none.
std::vector<int> assignBins(const BinGrid& bins, const std::vector<float>& corrected, const std::vector<Plane>& planes,
                            const std::vector<int>& support, int reach, double below, double above);

/// The planes present within `reach` bins of each bin (bit k set for plane k < 32).
std::vector<std::uint32_t> planesNear(const std::vector<int>& labels, int width, int height, int reach);

/// The scene of one round on the bins.
struct Scene {
    std::vector<Plane> planes;
    std::vector<int> label; ///< per bin
    int floor = -1;
    std::vector<double> albedo, spread; ///< relative (the brightest 1), per plane
};

/// The physical mode's result from its pixels' surfaces (`label`, -1: none), raw ranges and
/// estimated biases (metres along the ray) at the fitted `scale`, built on the robust mode's
/// result of the frame (physical_result.cpp).
GroundTruthResult finishPhysical(const Frame& frame, const RayTable& rays, const PixelRays& pixels, const Scene& scene,
                                 const std::vector<int>& label, const std::vector<float>& rangeRaw,
                                 const std::vector<float>& bias, double scale, int rounds, bool converged,
                                 double lastChangeM, GroundTruthResult robust,
                                 std::chrono::steady_clock::time_point started);

} // namespace tofmpi
