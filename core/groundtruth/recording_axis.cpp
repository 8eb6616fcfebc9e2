#include "groundtruth/recording_axis.h"

#include "common/error.h"
#include "groundtruth/floor_axis.h"
#include "groundtruth/groundtruth.h"
#include "io/recording.h"

#include <algorithm>
#include <cmath>

namespace tofmpi {

namespace {
double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / M_PI;
}
} // namespace

RecordingAxis estimateRecordingAxis(const Recording& rec, const RecordingAxisParams& p, const CancelCheck& cancelled)
{
    RecordingAxis out;
    const int n = rec.frameCount();
    const int m = std::max(1, std::min(n, p.maxFrames));
    std::vector<Eigen::Vector3d> axes;
    std::vector<int> frames;
    for (int k = 0; k < m && n > 0; ++k) {
        if (cancelled && cancelled())
            throw Cancelled();
        const int index = m == 1 ? 0 : int(std::lround(double(k) * (n - 1) / (m - 1)));
        const FloorEstimate e = estimateFloor(PointSet::fromFrame(rec.readFrame(index)), {Eigen::Vector3d::Zero(), p.minSupport});
        ++out.framesSampled;
        if (!e.found)
            continue;
        axes.push_back(e.axis);
        frames.push_back(index);
    }
    if (axes.empty())
        throw NoFloorError(rec.info().path + ": no floor in any of the " + std::to_string(out.framesSampled) +
                           " frames sampled for the recording's floor axis");
    // Consensus: the mean direction, then the mean of the axes near it (shrinking cones), so a
    // few frames whose floor was missed or mistaken do not pull it.
    Eigen::Vector3d a(0, 0, 0);
    for (const auto& x : axes)
        a += x;
    a.normalize();
    for (const double cone : {10.0, 5.0, 3.0, 3.0}) {
        Eigen::Vector3d sum(0, 0, 0);
        for (const auto& x : axes)
            if (angleDeg(x, a) <= cone)
                sum += x;
        if (sum.norm() > 0)
            a = sum.normalized();
    }
    out.axis = upwardAxis(a);
    pitchRollOfAxis(out.axis, out.pitchDeg, out.rollDeg);
    out.framesWithFloor = frames;
    std::vector<double> d;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        d.push_back(angleDeg(axes[i], out.axis));
        if (d.back() > kFrameAxisToleranceDeg)
            out.disagreeing.push_back(frames[i]);
    }
    std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
    out.spreadDeg = d[d.size() / 2];
    return out;
}

} // namespace tofmpi
