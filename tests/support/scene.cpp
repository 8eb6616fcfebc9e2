#include "support/scene.h"

#include "synth/raycast.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tofmpi::test {

namespace {

constexpr double kDeg = M_PI / 180.0;

struct Box {
    Eigen::Vector3d lo, hi;
    SceneLabel label;
};

} // namespace

SceneFrame renderScene(const SceneParams& p)
{
    std::mt19937_64 gen(p.seed * 0x9e3779b97f4a7c15ull + 12345);
    auto uni = [&](double a, double b) { return a + (b - a) * double(gen() >> 11) * (1.0 / 9007199254740992.0); };
    std::normal_distribution<double> gauss(0.0, 1.0); // only its sequence matters, not its exact values

    SceneFrame f;
    CameraModel& cam = f.camera;
    cam.width = p.width;
    cam.height = p.height;
    cam.K.fx = cam.K.fy = (p.width / 2.0) / std::tan(p.hfovDeg * kDeg / 2);
    cam.K.cx = (p.width - 1) / 2.0;
    cam.K.cy = (p.height - 1) / 2.0;
    cam.depthKind = p.depthKind;
    cam.source = IntrinsicsSource::User;

    double pitch = p.pitchDeg, height = p.cameraHeightM;
    const bool hasFloorPlane = p.kind != SceneParams::DeskFromAbove;
    std::vector<Box> boxes;
    double wallAhead = 1e30; // WallOnly: a wall across the view at this distance
    const double D = p.cornerDistanceM;
    if (p.kind == SceneParams::RoomCorner) {
        for (int k = 0; k < p.boxes; ++k) {
            const double sx = uni(0.3, 0.6), sy = uni(0.3, 0.6), sz = uni(0.2, 0.5);
            const double y0 = uni(1.6, std::max(1.7, D - 1.2)), x0 = uni(-0.9, 0.5);
            boxes.push_back({{x0, y0, 0}, {x0 + sx, y0 + sy, sz}, SceneBox});
        }
        for (int k = 0; k < p.desks; ++k) {
            const double w = uni(1.1, 1.5), dpt = uni(0.6, 0.8), top = uni(0.72, 0.78);
            const double x0 = uni(-1.0, 0.0) - w / 4, y0 = uni(1.1, 1.6);
            boxes.push_back({{x0, y0, top - 0.03}, {x0 + w, y0 + dpt, top}, SceneDesk});
            for (int lx = 0; lx < 2; ++lx)
                for (int ly = 0; ly < 2; ++ly) {
                    const double ax = lx ? x0 + w - 0.06 : x0 + 0.01, ay = ly ? y0 + dpt - 0.06 : y0 + 0.01;
                    boxes.push_back({{ax, ay, 0}, {ax + 0.05, ay + 0.05, top - 0.03}, SceneDesk});
                }
        }
    } else if (p.kind == SceneParams::WallOnly) {
        wallAhead = 1.0;
    } else { // a large desk right below a camera looking nearly straight down
        pitch = 85;
        height = 1.25;
        boxes.push_back({{-1.2, -1.2, 0.72}, {1.2, 1.2, 0.75}, SceneDesk});
    }

    // Camera -> room rotation: pitch down, then roll about the optical axis (right side up).
    const Eigen::Matrix3d R = cameraToRoom(pitch, p.yawDeg, p.rollDeg);
    const Eigen::Vector3d C(0, 0, height);
    f.floorNormal = R.transpose() * Eigen::Vector3d(0, 0, 1);
    f.floorD = height;

    const int w = p.width, h = p.height;
    f.depth.create(h, w, CV_32FC1);
    f.trueDepth.create(h, w, CV_32FC1);
    f.labels.create(h, w, CV_16UC1);
    const double A = p.mpiAmplitudeMm, L = std::max(1e-6, p.mpiDecayM);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            Eigen::Vector3d dc((u - cam.K.cx) / cam.K.fx, (v - cam.K.cy) / cam.K.fy, 1.0);
            dc.normalize();
            const Eigen::Vector3d d = R * dc;
            double best = 1e30;
            int label = SceneNone;
            double mpi = 0;
            auto take = [&](double t, int lab) {
                if (t > 1e-6 && t < best) {
                    best = t;
                    label = lab;
                }
            };
            if (hasFloorPlane && d.z() < 0)
                take(-C.z() / d.z(), SceneFloor);
            if (d.z() > 0)
                take((2.7 - C.z()) / d.z(), SceneWall);
            if (p.kind == SceneParams::RoomCorner) {
                if (d.y() - d.x() > 1e-12)
                    take((D - (C.y() - C.x())) / (d.y() - d.x()), SceneWall);
                if (d.y() + d.x() > 1e-12)
                    take((D - (C.y() + C.x())) / (d.y() + d.x()), SceneWall);
                if (d.y() < 0)
                    take((-2.0 - C.y()) / d.y(), SceneWall);
            } else if (d.y() > 1e-12) {
                take((wallAhead - C.y()) / d.y(), SceneWall);
            }
            for (const Box& b : boxes) {
                int axis = -1;
                const double t = rayBoxEntry(b.lo, b.hi, C, d, axis);
                if (t > 0 && t < best) {
                    best = t;
                    label = b.label;
                }
            }
            if (label == SceneNone || best > 15) {
                f.depth.at<float>(v, u) = 0;
                f.trueDepth.at<float>(v, u) = 0;
                f.labels.at<std::uint16_t>(v, u) = SceneNone;
                continue;
            }
            const Eigen::Vector3d P = C + best * d;
            if (p.kind == SceneParams::RoomCorner) {
                // Multipath lengthens the range near concave corners.
                const double sl = std::abs(P.y() - P.x() - D) / std::sqrt(2.0);
                const double sr = std::abs(P.y() + P.x() - D) / std::sqrt(2.0);
                if (label == SceneFloor) {
                    double s = std::min(sl, sr);
                    for (const Box& b : boxes) // boxes make corners; a desk's thin legs do not
                        if (b.label == SceneBox)
                            s = std::min(s, footprintDistance(b.lo, b.hi, P.x(), P.y()));
                    mpi = A * std::exp(-s / L);
                } else if (P.z() < 2.6 && label != SceneDesk) {
                    mpi = 0.5 * A * std::exp(-P.z() / L);
                }
            }
            const double toDepth = p.depthKind == DepthKind::Radial ? 1.0 : dc.z();
            const double measured = best + mpi * 1e-3 + gauss(gen) * p.noiseRelative * best;
            const bool hole = uni(0, 1) < p.holeFraction;
            f.trueDepth.at<float>(v, u) = float(best * toDepth * 1e3);
            f.depth.at<float>(v, u) = hole ? 0.0f : float(std::round(measured * toDepth * 1e3));
            f.labels.at<std::uint16_t>(v, u) = std::uint16_t(label);
        }
    // A few round holes (dark or specular patches).
    for (int k = 0; k < 3; ++k) {
        const int cx = int(uni(0, w)), cy = int(uni(0, h)), r = int(uni(2, 3 + w / 64.0));
        for (int y = std::max(0, cy - r); y < std::min(h, cy + r + 1); ++y)
            for (int x = std::max(0, cx - r); x < std::min(w, cx + r + 1); ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
                    f.depth.at<float>(y, x) = 0;
    }
    return f;
}

} // namespace tofmpi::test
