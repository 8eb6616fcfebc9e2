#pragma once
/// @file merge.h
/// Two reviewers' projects of one recording, merged (`tofmpi review --merge A B --out C`,
/// ReviewProject::merge). The recordings must be the same (size, hash and frame count). Frame by
/// frame, the merged project starts from A and:
///  - both reviewers made the same decision (or neither decided): A's frame is kept (B's note is
///    added when it differs, and the note says when B used other parameters);
///  - one decided, the other left it pending: that decision is taken, with its note, reviewer,
///    time and the parameters it was made with (B's defaults when B's frame had none of its own);
///  - they decided differently: a conflict. The frame becomes flagged, its note names both
///    decisions with their reviewers and notes, and A's parameters are kept (the note says when
///    B's differ).
/// The audit trail is A's, then one "merge" event naming the two projects and the counts, then
/// B's events (actions marked "second:", their own times and reviewers), then an event for every
/// frame the merge changed: "merge:accept|reject|flag", or "merge:note" for a note only.
/// The recordings must match in size, hash, frame count and, when both name one, ROS topic.
/// Agreement is reported over the frames both decided: the count of equal decisions and Cohen's
/// kappa over accepted / rejected / flagged.

#include "review/project.h"

#include <optional>
#include <string>
#include <vector>

namespace tofmpi {

struct ReviewMergeReport {
    std::string first, second, out;   ///< the projects' paths
    std::string firstReviewer, secondReviewer; ///< who decided most of each project's frames
    int frames = 0;
    int bothDecided = 0;              ///< frames neither left pending
    int agreements = 0;               ///< of those, the same decision
    int conflicts = 0;                ///< of those, different decisions (now flagged)
    int onlyFirst = 0, onlySecond = 0; ///< decided in one project only (taken)
    int neither = 0;                  ///< pending in both
    /// Cohen's kappa over the frames both decided; none when it is undefined (no such frame, or
    /// both reviewers used one status only, so that chance agreement is 1).
    std::optional<double> kappa;
    std::vector<int> conflictFrames;
    QJsonObject toJson() const;
};

/// A merged project's conflicts: the frames a merge flagged because the two reviewers decided
/// differently (its "merge:flag" events), with the merge's note naming both decisions. A frame
/// decided again since is still listed (the studio's Conflicts filter shows what was disputed).
struct MergeConflict {
    int frame = 0;
    std::string note; ///< "conflict: accepted by ana (...) vs rejected by ben (...)"
};
std::vector<MergeConflict> mergeConflicts(const ReviewProject& project);

/// Cohen's kappa of two raters' labels (the same length, categories 0..k-1); none when undefined.
std::optional<double> cohensKappa(const std::vector<int>& a, const std::vector<int>& b, int categories);

} // namespace tofmpi
