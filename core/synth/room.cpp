// Ray casting of the synthetic room. Room coordinates: x right, y forward, z up, floor z = 0.
// The camera frame is OpenCV's (x right, y down, z forward).

#include "synth/synth.h"

#include "synth/raycast.h"
#include "geometry/cloud.h"

#include <Eigen/Geometry>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace tofmpi {

namespace {

constexpr double kRearWallY = -1.5; ///< wall behind the start position

std::uint64_t splitmix(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// Deterministic uniform / normal numbers (std:: distributions differ between libraries).
class Rng {
public:
    explicit Rng(std::uint64_t seed) : gen_(splitmix(seed)) {}
    double uniform() { return double(gen_() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    double normal()
    {
        if (haveSpare_) {
            haveSpare_ = false;
            return spare_;
        }
        double u1 = uniform();
        while (u1 <= 1e-300)
            u1 = uniform();
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1));
        spare_ = r * std::sin(2 * M_PI * u2);
        haveSpare_ = true;
        return r * std::cos(2 * M_PI * u2);
    }

private:
    std::mt19937_64 gen_;
    double spare_ = 0;
    bool haveSpare_ = false;
};

using Box = SynthBox;

std::vector<Box> makeBoxes(const SynthParams& p)
{
    Rng rng(p.seed * 7919 + 17);
    std::vector<Box> boxes;
    for (int k = 0; k < p.boxes; ++k) {
        const double sx = rng.uniform(0.3, 0.6), sy = rng.uniform(0.3, 0.6), sz = rng.uniform(0.2, 0.5);
        const double halfW = p.roomWidthM / 2;
        const double x0 = rng.uniform(-halfW + 0.2, std::max(-halfW + 0.2, halfW - 0.2 - sx));
        const double yMin = std::min(1.4, p.wallDistanceM - 0.3 - sy);
        const double y0 = rng.uniform(yMin, std::max(yMin, p.wallDistanceM - 0.2 - sy));
        boxes.push_back({{x0, y0, 0.0}, {x0 + sx, y0 + sy, sz}});
    }
    return boxes;
}

} // namespace

SynthFrame renderSynthFrame(const SynthParams& p, int index)
{
    p.validate();
    const CameraModel cam = p.camera();
    // A given sensor's rays (undistorted), else the pinhole's.
    const std::shared_ptr<const RayTable> sensorRays = p.sensor.valid() ? rayTableFor(cam) : nullptr;
    const int w = p.width, h = p.height;
    const double t = p.frames > 1 ? double(index) / (p.frames - 1) : 0.5;
    SynthFrame out;
    out.pitchDeg = p.pitchDeg + p.pitchSweepDeg * (t - 0.5);
    out.yawDeg = p.yawSweepDeg * (t - 0.5);
    out.positionM = Eigen::Vector3d(0.0, p.walkM * t, p.cameraHeightM);
    const Eigen::Matrix3d R = cameraToRoom(out.pitchDeg, out.yawDeg);
    out.floor.normal = R.transpose() * Eigen::Vector3d(0, 0, 1);
    out.floor.d = out.positionM.z();

    const std::vector<Box> boxes = makeBoxes(p);
    Rng rng(p.seed ^ splitmix(std::uint64_t(index) + 1));
    out.depth.create(h, w, CV_16UC1);
    out.trueDepth.create(h, w, CV_16UC1);
    out.trueDepthF.create(h, w, CV_32FC1);
    out.ab.create(h, w, CV_16UC1);
    out.labels.create(h, w, CV_16UC1);
    out.mpiMm.create(h, w, CV_32FC1);
    const Eigen::Vector3d C = out.positionM;
    const double halfW = p.roomWidthM / 2;
    const double A = p.mpiAmplitudeMm, L = std::max(1e-6, p.mpiDecayM);
    const bool physical = p.mpiModel == MpiModel::Physical;
    SurfaceHits hits;
    std::vector<float> toDepthOf;
    if (physical) {
        // The frame's albedos, from their own generator (the heuristic frames' draws stay).
        Rng arng(p.seed * 104729 + std::uint64_t(index) * 7 + 3);
        const PhysicalMpiParams& m = p.physical;
        auto draw = [&](double a) { return std::clamp(a + m.albedoJitter * arng.uniform(-1, 1), 0.02, 1.0); };
        out.floorAlbedo = draw(m.floorAlbedo);
        out.wallAlbedo = draw(m.wallAlbedo);
        out.ceilingAlbedo = draw(m.ceilingAlbedo);
        out.boxAlbedo = draw(m.boxAlbedo);
        hits.allocate(w, h);
        toDepthOf.resize(std::size_t(w) * std::size_t(h));
    }

    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            Eigen::Vector3d dc((u - cam.K.cx) / cam.K.fx, (v - cam.K.cy) / cam.K.fy, 1.0);
            if (sensorRays) {
                const std::size_t r = std::size_t(v) * std::size_t(w) + std::size_t(u);
                dc = Eigen::Vector3d(sensorRays->x()[r], sensorRays->y()[r], 1.0);
            }
            dc.normalize();
            const Eigen::Vector3d dw = R * dc;
            // Inside the convex room the first wall hit is the nearest positive crossing.
            double best = 1e30;
            int label = LabelNone;
            Eigen::Vector3d normal(0, 0, 1);
            const double bounds[3][2] = {{-halfW, halfW}, {kRearWallY, p.wallDistanceM}, {0.0, p.roomHeightM}};
            const int labels[3][2] = {{LabelLeftWall, LabelRightWall}, {LabelRearWall, LabelBackWall},
                                      {LabelFloor, LabelCeiling}};
            for (int a = 0; a < 3; ++a)
                for (int s = 0; s < 2; ++s) {
                    if (std::abs(dw[a]) < 1e-12)
                        continue;
                    const double tt = (bounds[a][s] - C[a]) / dw[a];
                    if (tt > 1e-6 && tt < best) {
                        best = tt;
                        label = labels[a][s];
                        normal = Eigen::Vector3d::Unit(a) * (s == 0 ? 1.0 : -1.0);
                    }
                }
            for (std::size_t b = 0; b < boxes.size(); ++b) {
                int axis = -1;
                const double tb = rayBoxEntry(boxes[b].lo, boxes[b].hi, C, dw, axis);
                if (tb > 0 && tb < best && axis >= 0) {
                    best = tb;
                    label = LabelBoxFirst + int(b);
                    normal = Eigen::Vector3d::Unit(axis) * (dw[axis] > 0 ? -1.0 : 1.0);
                }
            }
            const Eigen::Vector3d P = C + best * dw;
            if (physical) {
                const std::size_t i = std::size_t(v) * std::size_t(w) + std::size_t(u);
                const double toDepth = p.depthKind == DepthKind::Radial ? 1.0 : dc.z();
                hits.point[i] = P.cast<float>();
                hits.normal[i] = normal.cast<float>();
                hits.albedo[i] = float(label == LabelFloor ? out.floorAlbedo
                                       : label == LabelCeiling ? out.ceilingAlbedo
                                       : label >= LabelBoxFirst ? out.boxAlbedo
                                                                : out.wallAlbedo);
                // A pixel's solid angle: cos^3 of its angle off the axis over fx fy.
                hits.solidAngle[i] = label == LabelNone ? 0.f : float(std::pow(dc.z(), 3) / (cam.K.fx * cam.K.fy));
                int face = 0;
                for (int a = 0; a < 3; ++a)
                    if (normal[a] != 0)
                        face = 2 * a + (normal[a] > 0 ? 1 : 0);
                hits.surface[i] = std::uint16_t(label * 8 + face);
                toDepthOf[i] = float(toDepth);
                const double trueMm = best * toDepth * 1e3;
                out.trueDepthF.at<float>(v, u) = float(trueMm);
                out.trueDepth.at<std::uint16_t>(v, u) = cv::saturate_cast<std::uint16_t>(trueMm);
                out.labels.at<std::uint16_t>(v, u) = std::uint16_t(label);
                continue;
            }
            // MPI-like bias: light bounces in concave corners lengthen the measured path.
            double mpi = 0;
            if (label == LabelFloor) {
                double s = std::min({p.wallDistanceM - P.y(), halfW - std::abs(P.x()), P.y() - kRearWallY});
                for (const Box& b : boxes)
                    s = std::min(s, footprintDistance(b.lo, b.hi, P.x(), P.y()));
                mpi = A * std::exp(-std::max(0.0, s) / L);
            } else if (label != LabelCeiling && label != LabelNone && normal.z() == 0.0) {
                mpi = A * p.mpiWallFactor * std::exp(-std::max(0.0, P.z()) / L);
            }
            const double range = best;
            const double measured = range + mpi * 1e-3 + rng.normal() * p.noiseRelative * range;
            const double toDepth = p.depthKind == DepthKind::Radial ? 1.0 : dc.z();
            const double trueMm = range * toDepth * 1e3;
            out.trueDepthF.at<float>(v, u) = float(trueMm);
            out.trueDepth.at<std::uint16_t>(v, u) = cv::saturate_cast<std::uint16_t>(trueMm);
            const bool valid = range <= p.maxRangeM && rng.uniform() >= p.holeFraction;
            out.depth.at<std::uint16_t>(v, u) =
                valid ? cv::saturate_cast<std::uint16_t>(measured * toDepth * 1e3) : 0;
            out.labels.at<std::uint16_t>(v, u) = std::uint16_t(label);
            out.mpiMm.at<float>(v, u) = float(mpi);
            const double albedo = label == LabelFloor ? 0.55 : label >= LabelBoxFirst ? 0.45 : 0.8;
            const double cosi = std::abs(normal.dot(dw));
            const double ab = 4095.0 * std::min(1.0, 0.35 * albedo * cosi / std::max(0.05, range * range)) +
                              rng.normal() * 4.0;
            out.ab.at<std::uint16_t>(v, u) = valid ? cv::saturate_cast<std::uint16_t>(ab) : 0;
        }
    if (physical) {
        // The pulsed camera's one-bounce measurement, then shot noise on the returned energy
        // (sigma grows as 1 / sqrt(energy): dark and grazing surfaces are noisier) and holes
        // where too little returns.
        const PhysicalReturn ret = simulatePhysicalReturn(hits, C, boxes, p.physical);
        const PhysicalMpiParams& m = p.physical;
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                const std::size_t i = std::size_t(v) * std::size_t(w) + std::size_t(u);
                const double range = ret.rangeM.at<float>(v, u), energy = ret.energy.at<float>(v, u);
                const double trueRange = hits.solidAngle[i] > 0 ? (hits.point[i].cast<double>() - C).norm() : 0.0;
                const double sigma = energy > 0 ? m.noiseAtOneMetreM * std::sqrt(0.5 / energy) : 0.0;
                const double measured = range + rng.normal() * sigma;
                const bool valid = range > 0 && energy >= m.minSignal && measured <= p.maxRangeM &&
                                   rng.uniform() >= p.holeFraction;
                out.depth.at<std::uint16_t>(v, u) =
                    valid ? cv::saturate_cast<std::uint16_t>(measured * toDepthOf[i] * 1e3) : 0;
                out.mpiMm.at<float>(v, u) = range > 0 ? float((range - trueRange) * 1e3) : 0.f;
                const double ab = 4095.0 * std::min(1.0, 1.4 * energy) + rng.normal() * 4.0;
                out.ab.at<std::uint16_t>(v, u) = valid ? cv::saturate_cast<std::uint16_t>(ab) : 0;
            }
    }
    // Small round holes (absorbing or specular patches).
    for (int k = 0; k < p.holeBlobs; ++k) {
        const int cx = int(rng.uniform(0, w)), cy = int(rng.uniform(0, h));
        const int r = int(rng.uniform(2, 3 + std::max(2, w / 64)));
        for (int y = std::max(0, cy - r); y < std::min(h, cy + r + 1); ++y)
            for (int x = std::max(0, cx - r); x < std::min(w, cx + r + 1); ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) {
                    out.depth.at<std::uint16_t>(y, x) = 0;
                    out.ab.at<std::uint16_t>(y, x) = 0;
                }
    }
    return out;
}

} // namespace tofmpi
