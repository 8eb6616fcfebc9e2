#pragma once
/// @file batch_gt.h
/// `tofmpi batch-gt`: the ground truth of whole recordings without a review. Every frame gets
/// the engine's ground truth with one parameter set; the acceptance rule accepts it or leaves it
/// pending for a curator (the note says which clause failed). The results go to review projects
/// `DIR/<recording name>.tofmpi.json` that the studio opens for the later review, to the
/// ground-truth cache `DIR/<recording name>.gt/` (gt_cache.h: `export-dataset` reuses it) and
/// to DIR/manifest.{json,csv}.
///
/// An existing project in DIR is updated, never overwritten: frames a curator already decided
/// (not pending) keep their decision. A shard (`--shard K/N`) writes only its manifest; `tofmpi
/// merge DIR` joins the shards' manifests and then writes the projects.

#include "batch/accept_rule.h"
#include "batch/batch_run.h"
#include "groundtruth/params.h"
#include "io/recording.h"

#include <QJsonObject>

#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

struct BatchGtParams {
    std::vector<std::string> recordings;
    std::string outDir;
    GroundTruthParams params;
    /// Estimate each recording's consensus floor axis first (estimateRecordingAxis) and use it
    /// for all its frames (AxisSource::Recording); the projects keep it in their parameters.
    bool recordingAxis = false;
    AcceptRule rule = parseAcceptRule(defaultAcceptRule());
    bool cache = true;   ///< write the ground-truth cache
    Shard shard;
    int jobs = 1;
    bool resume = false;
    OpenOptions open;
    /// Throws Error(Usage) naming the bad value.
    void validate() const;
};

BatchSummary batchGroundTruth(const BatchGtParams& params,
                              const std::function<void(const BatchProgress&)>& progress = {},
                              const std::function<void(const BatchFailure&)>& failed = {});

/// Writes or updates the review projects of a finished (whole or merged) batch-gt manifest in
/// `outDir`; returns counts {"projects", "decided", "kept"} (kept: frames already decided).
/// Throws Error(InvalidInput) when a project belongs to another recording or is locked by a
/// studio.
QJsonObject writeBatchGtProjects(const QJsonObject& manifest, const std::string& outDir);

} // namespace tofmpi
