#pragma once
/// @file quality_scan.h
/// The quality of every frame of a recording, for triage: the ground truth of each frame with
/// its own parameters (ReviewProject::paramsFor), kept as its ResultSummary (inlier fraction,
/// floor RMS raw and after, fill rate, loose/tight normal angle, the floor axis's pitch and
/// roll, the physical mode's multipath estimate, warnings). The studio fills its frame table
/// with it on a worker and caches the summaries in the review project; `tofmpi review REC
/// --scan` does the same headless.
///
/// A frame whose summary was made with its current parameters (same paramsFingerprint) is not
/// computed again, so a scan after a parameter change recomputes only the frames it touched.

#include "common/cancel.h"
#include "groundtruth/params.h"
#include "review/project.h"

#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

class Recording;

struct QualityScanItem {
    int frame = 0;
    GroundTruthParams params;
};

struct QualityScanParams {
    std::vector<QualityScanItem> items; ///< the frames to compute, in this order
    int jobs = 2;                       ///< worker threads (1..256)
    /// Workers at the lowest scheduling priority (SCHED_IDLE on Linux), so that an interactive
    /// program using the same cores is not slowed down.
    bool background = false;
    /// Throws Error(Usage) naming the bad value.
    void validate(int frameCount) const;
};

/// Puts the calling thread at the lowest scheduling priority (SCHED_IDLE on Linux: it runs
/// only when a core would otherwise idle; threads it starts inherit it). Never needs a
/// privilege; where it is refused the thread stays as it was.
void lowerCurrentThreadPriority();

/// The frames of `project` to scan with their parameters: those whose summary is missing or
/// stale (made with other parameters), or all of them with `all`.
std::vector<QualityScanItem> qualityScanItems(const ReviewProject& project, bool all = false);

/// True when frame `index`'s summary was made with its current parameters.
bool summaryIsCurrent(const ReviewProject& project, int index);

struct QualityScanReport {
    int computed = 0;   ///< frames with a ground truth
    int failed = 0;     ///< frames without (unreadable, no floor, the engine refused)
    bool cancelled = false;
    double seconds = 0;
};

/// Computes the items' summaries. `done(frame, summary)` is called for each frame, from the
/// worker threads but one call at a time; a frame that cannot be read or has no floor gets a
/// failed summary naming the frame and the reason (and the parameters' fingerprint), it does
/// not stop the scan. `cancelled` is polled between frames and inside the engine; once it
/// returns true no frame is started, the running ones are abandoned and the report says
/// cancelled. Throws Error(Usage) for bad parameters.
QualityScanReport scanQuality(const Recording& recording, const QualityScanParams& params,
                              const std::function<void(int frame, const ResultSummary& summary)>& done,
                              const CancelCheck& cancelled = {});

} // namespace tofmpi
