#pragma once
/// @file compare.h
/// Two correction models measured on the same frames (`tofmpi eval --model A --model B`): a
/// paired comparison of their corrected floor RMS, frame by frame, as engineers compare
/// models: the wins of each, and the mean difference A - B with a bootstrap 95 % interval
/// (the frames resampled with replacement, the 2.5th and 97.5th percentiles of the resampled
/// means). An interval that excludes 0 says the difference is more than the frames' scatter.

#include "model/evaluate.h"

#include <QJsonObject>

#include <cstdint>
#include <string>

namespace tofmpi {

struct PairedComparison {
    std::string a, b;              ///< the two models' names (as given)
    int frames = 0;                ///< frames measured by both (failed frames are left out)
    int winsA = 0, winsB = 0, ties = 0; ///< lower corrected RMS; a tie is within kTieMm
    double meanA = 0, meanB = 0;   ///< mean corrected floor RMS of each over those frames (mm)
    double meanDifferenceMm = 0;   ///< mean of A - B (negative: A better)
    double ciLowMm = 0, ciHighMm = 0; ///< bootstrap 95 % interval of the mean difference
    int resamples = 0;
    static constexpr double kTieMm = 0.01;
    QJsonObject toJson() const;
};

/// Pairs the frames of `a` and `b` by index (the two reports must come from the same frames:
/// evaluateModel with the same EvalParams) and compares them; `seed` makes the bootstrap
/// reproducible. Throws Error(Usage) when the reports are of different frames, Error(InvalidInput)
/// when no frame was measured by both.
PairedComparison comparePaired(const EvaluationReport& a, const EvaluationReport& b, const std::string& nameA,
                               const std::string& nameB, int resamples = 10000, std::uint64_t seed = 1);

} // namespace tofmpi
