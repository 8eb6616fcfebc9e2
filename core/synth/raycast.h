#pragma once
/// @file raycast.h
/// Ray casting primitives shared by the synthetic rooms of `tofmpi synth` and the test scenes.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace tofmpi {

/// Camera -> room rotation (room: x right, y forward, z up; camera: OpenCV's x right, y down,
/// z forward) of a camera yawed by yawDeg, pitched down by pitchDeg, then rolled about its
/// optical axis by rollDeg (right side up positive). Its floor normal is axisFromPitchRoll().
inline Eigen::Matrix3d cameraToRoom(double pitchDeg, double yawDeg, double rollDeg = 0)
{
    const double th = pitchDeg * M_PI / 180, ps = yawDeg * M_PI / 180, ph = rollDeg * M_PI / 180;
    const Eigen::Vector3d fwd(std::sin(ps) * std::cos(th), std::cos(ps) * std::cos(th), -std::sin(th));
    const Eigen::Vector3d right0(std::cos(ps), -std::sin(ps), 0.0);
    const Eigen::Vector3d down0 = fwd.cross(right0);
    Eigen::Matrix3d R;
    R.col(0) = std::cos(ph) * right0 - std::sin(ph) * down0;
    R.col(1) = std::sin(ph) * right0 + std::cos(ph) * down0;
    R.col(2) = fwd;
    return R;
}

/// Ray-box slab test of the axis-aligned box [lo, hi]: the entry distance (> 0) along `d` from
/// `o` and the axis of the face hit, or -1 when the ray misses (or starts inside). In the
/// vectors' precision (float for the multipath simulation's many segments).
template <typename S>
inline S rayBoxEntry(const Eigen::Matrix<S, 3, 1>& lo, const Eigen::Matrix<S, 3, 1>& hi,
                     const Eigen::Matrix<S, 3, 1>& o, const Eigen::Matrix<S, 3, 1>& d, int& axis)
{
    S tmin = S(-1e30), tmax = S(1e30);
    axis = -1;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < S(1e-12)) {
            if (o[a] < lo[a] || o[a] > hi[a])
                return -1;
            continue;
        }
        S t1 = (lo[a] - o[a]) / d[a], t2 = (hi[a] - o[a]) / d[a];
        if (t1 > t2)
            std::swap(t1, t2);
        if (t1 > tmin) {
            tmin = t1;
            axis = a;
        }
        tmax = std::min(tmax, t2);
        if (tmin > tmax)
            return -1;
    }
    return tmin > S(1e-6) ? tmin : -1;
}

/// Distance in the floor plane from (x, y) to the footprint of the box [lo, hi] (0 inside).
inline double footprintDistance(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double x, double y)
{
    const double dx = std::max({lo.x() - x, 0.0, x - hi.x()});
    const double dy = std::max({lo.y() - y, 0.0, y - hi.y()});
    return std::hypot(dx, dy);
}

} // namespace tofmpi
