#pragma once
/// @file recording_axis.h
/// The floor axis of a whole recording: the robust consensus of its frames' own estimates
/// (floor_axis.h), so that every frame of a rig that did not move is rectified along the same
/// axis; frames whose own estimate disagrees are listed (computeGroundTruth with
/// AxisSource::Recording also warns about them one by one).

#include "common/cancel.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace tofmpi {

class Recording;

struct RecordingAxisParams {
    int maxFrames = 24;           ///< frames sampled evenly over the recording at most
    std::size_t minSupport = 500; ///< as GroundTruthParams::minInliers
};

struct RecordingAxis {
    Eigen::Vector3d axis{0, -1, 0}; ///< unit, up
    double pitchDeg = 0, rollDeg = 0;
    int framesSampled = 0;
    std::vector<int> framesWithFloor; ///< the sampled frames whose own floor was found
    double spreadDeg = 0;             ///< median angle of those frames' axes from `axis`
    std::vector<int> disagreeing;     ///< sampled frames more than kFrameAxisToleranceDeg from it
};

/// Estimates the recording's axis. Throws NoFloorError naming the recording when none of the
/// sampled frames has a floor, Error(InvalidInput) for unreadable frames, Cancelled when
/// `cancelled` says so (polled between frames).
RecordingAxis estimateRecordingAxis(const Recording& recording, const RecordingAxisParams& params = {},
                                    const CancelCheck& cancelled = {});

} // namespace tofmpi
