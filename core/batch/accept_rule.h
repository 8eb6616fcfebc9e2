#pragma once
/// @file accept_rule.h
/// The automatic acceptance rule of `tofmpi batch-gt --accept-if EXPR`: clauses
/// `NAME OP NUMBER` joined by `&&` (or `and`), OP one of < <= > >= == !=, over the numbers of a
/// ground-truth result:
///   inlier_fraction   tight inliers / valid points      loose_fraction  loose inliers / valid points
///   floor_fraction    floor pixels / valid points       fill_rate       floor pixels with ground truth
///   floor_rms_before_mm, floor_rms_after_mm             normals_angle_deg (loose vs tight normal)
///   tight_inliers, loose_inliers, floor_pixels, changed_pixels, valid_points
///   warnings          how many warnings the result carries
/// and over a correction model's error against the frame's ground truth (review/model_scan.h),
/// where a model is given (the studio's active model, `tofmpi review --where RULE --model M`):
///   model_floor_rms_mm, model_raw_floor_rms_mm (the raw depth's, same pixels), model_rms_mm
/// A result with a warning (something the engine cannot stand behind) is left for review unless
/// the rule has a clause on `warnings` (e.g. `warnings <= 1`) or is `always`.
/// `always` accepts every frame whose ground truth was made, `never` none (all left for review).

#include "review/project.h"

#include <string>
#include <vector>

namespace tofmpi {

struct AcceptRule {
    struct Clause {
        std::string name, op;
        double value = 0;
    };
    std::vector<Clause> clauses;
    bool never = false; ///< `never`; `always` is the rule without clauses
    std::string text; ///< as given

    /// True when the summary is valid, carries no warning (see above) and every clause holds;
    /// otherwise `why` (optional) gets the reason, e.g. "floor_rms_after_mm = 6.1, not <= 5".
    /// Clauses on the model_ quantities need `model`, a valid model error of the same frame
    /// (without one they do not hold, and `why` says so).
    bool accepts(const ResultSummary& summary, std::string* why = nullptr, const ModelError* model = nullptr) const;
    /// accepts() on frame `index`'s summary in `project`, and only when that summary was made
    /// with the frame's current parameters (quality_scan.h summaryIsCurrent): a decision is
    /// never taken on numbers of other parameters. The model clauses take the frame's current
    /// error of `modelKey` (model_scan.h currentModelError; ModelRunner::modelKey in the studio).
    bool acceptsFrame(const ReviewProject& project, int index, std::string* why = nullptr,
                      const std::string& modelKey = {}) const;
    /// Whether a clause is on a model_ quantity.
    bool usesModel() const;
};

/// Throws Error(Usage) naming the clause and what is wrong (unknown name, operator, number).
AcceptRule parseAcceptRule(const std::string& text);
/// The rule used without --accept-if.
const char* defaultAcceptRule();
/// The names a clause may use (`withModel`: with the model_ quantities).
std::vector<std::string> acceptRuleNames(bool withModel = true);

} // namespace tofmpi
