#pragma once
/// @file physical.h
/// One-bounce multipath of a pulsed ToF camera (`tofmpi synth --mpi-model physical`).
///
/// The source is a point at the camera lighting its field of view, so the lit surfaces are the
/// ones the camera sees. A pixel's surface point x receives the direct return (delay 2|x|/c,
/// weight cos(n_x, -x) / |x|^2) and, from every lit patch y, the one-bounce return source -> y ->
/// x -> camera (delay (|y| + |x - y| + |x|) / c, weight (rho_y / pi) * Omega_y * cos(n_y, x - y) *
/// cos(n_x, y - x) / |x - y|^2, Omega_y the patch's solid angle seen from the source), where y
/// and x see each other (boxes occlude; the room is convex). The weights are relative to the
/// direct term: the albedo of x and the source's intensity cancel.
///
/// Pulsed measurement (Perenzoni & Stoppa 2011): a rectangular pulse of width T and two gates
/// [0, T] and [T, 2T]; a return of delay tau and energy e adds e (T - tau) to gate 1 and e tau
/// to gate 2 when tau <= T, and e (2T - tau) to gate 2 only when T < tau < 2T (later returns are
/// lost). The delay is T * Q2 / (Q1 + Q2): with every return in the first window it is the
/// energy-weighted mean delay. T = 0 stands for that ideal window.
///
/// Approximation (its error is measured in the tests against the dense sum): the lit patches
/// are the pixels of blocks of `patchStep` x `patchStep` grouped by surface, each at its points'
/// centroid with their summed solid angle; a patch closer to x than twice its size is summed
/// pixel by pixel. The indirect sums are computed every `receiverStep` pixels and interpolated
/// within a surface; pixels without receivers of their own surface around them are summed
/// exactly.

#include <Eigen/Core>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <vector>

namespace tofmpi {

struct PhysicalMpiParams {
    double floorAlbedo = 0.35, wallAlbedo = 0.7, ceilingAlbedo = 0.7, boxAlbedo = 0.5;
    double albedoJitter = 0;      ///< each surface's albedo drawn per frame within +- this
    double pulseNs = 0;           ///< pulse width T (ns); 0: every return inside the window
    int patchStep = 8;            ///< lit patches: blocks of this many pixels a side
    int receiverStep = 4;         ///< indirect sums every this many pixels, interpolated
    double noiseAtOneMetreM = 0.002; ///< range sigma of albedo 0.5 at 1 m, normal incidence
    double minSignal = 0.002;     ///< returned energy (albedo * cos / r^2) below it: a hole
    /// Throws Error(Usage) naming the first bad value.
    void validate() const;
};

/// A box of the room (axis-aligned, room coordinates).
struct SynthBox {
    Eigen::Vector3d lo, hi;
};

/// What the camera sees at each pixel, in room coordinates.
struct SurfaceHits {
    int width = 0, height = 0;
    std::vector<Eigen::Vector3f> point;  ///< surface point
    std::vector<Eigen::Vector3f> normal; ///< unit, towards the room's inside
    std::vector<float> albedo;
    std::vector<float> solidAngle;       ///< of the pixel from the camera (sr)
    std::vector<std::uint16_t> surface;  ///< surfaces differ in label or normal
    /// width x height pixels that see nothing (solid angle 0).
    void allocate(int width, int height);
};

struct PhysicalReturn {
    cv::Mat rangeM;   ///< CV_32FC1 measured range (half the measured path), 0 where lost
    cv::Mat energy;   ///< CV_32FC1 direct + indirect energy (albedo * weight)
    cv::Mat indirect; ///< CV_32FC1 indirect energy relative to the direct
};

/// The noise-free measurement of every pixel seen from camera position `camera` (room
/// coordinates) with the two-gate model above.
PhysicalReturn simulatePhysicalReturn(const SurfaceHits& hits, const Eigen::Vector3d& camera,
                                      const std::vector<SynthBox>& boxes, const PhysicalMpiParams& params);

} // namespace tofmpi
