#include "model/compare.h"

#include "common/error.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace tofmpi {

PairedComparison comparePaired(const EvaluationReport& a, const EvaluationReport& b, const std::string& nameA,
                               const std::string& nameB, int resamples, std::uint64_t seed)
{
    if (a.source != b.source || a.frames.size() != b.frames.size())
        throwUsageError("models can be compared only on the same frames (" + a.source + " vs " + b.source + ")");
    if (resamples < 100 || resamples > 10000000)
        throwUsageError("the bootstrap needs 100..10000000 resamples");
    PairedComparison c;
    c.a = nameA, c.b = nameB, c.resamples = resamples;
    std::vector<double> diff;
    double sumA = 0, sumB = 0;
    for (std::size_t i = 0; i < a.frames.size(); ++i) {
        const FrameEvaluation& fa = a.frames[i];
        const FrameEvaluation& fb = b.frames[i];
        if (fa.index != fb.index)
            throwUsageError("models can be compared only on the same frames (frame " + std::to_string(fa.index) +
                            " against " + std::to_string(fb.index) + ")");
        if (!fa.error.empty() || !fb.error.empty() || !std::isfinite(fa.correctedRmsMm) ||
            !std::isfinite(fb.correctedRmsMm))
            continue;
        const double d = fa.correctedRmsMm - fb.correctedRmsMm;
        diff.push_back(d);
        sumA += fa.correctedRmsMm, sumB += fb.correctedRmsMm;
        if (std::abs(d) <= PairedComparison::kTieMm)
            ++c.ties;
        else
            ++(d < 0 ? c.winsA : c.winsB);
    }
    if (diff.empty())
        throwInputError(a.source, "no frame was measured by both models");
    const double n = double(diff.size());
    c.frames = int(diff.size());
    c.meanA = sumA / n, c.meanB = sumB / n;
    double sum = 0;
    for (double d : diff)
        sum += d;
    c.meanDifferenceMm = sum / n;
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, diff.size() - 1);
    std::vector<double> means(static_cast<std::size_t>(resamples));
    for (double& m : means) {
        double s = 0;
        for (std::size_t k = 0; k < diff.size(); ++k)
            s += diff[pick(rng)];
        m = s / n;
    }
    std::sort(means.begin(), means.end());
    auto quantile = [&](double q) {
        const double pos = q * double(means.size() - 1);
        const std::size_t lo = std::size_t(std::floor(pos));
        const std::size_t hi = std::min(means.size() - 1, lo + 1);
        return means[lo] + (pos - double(lo)) * (means[hi] - means[lo]);
    };
    c.ciLowMm = quantile(0.025), c.ciHighMm = quantile(0.975);
    return c;
}

QJsonObject PairedComparison::toJson() const
{
    QJsonObject o;
    o["a"] = QString::fromStdString(a);
    o["b"] = QString::fromStdString(b);
    o["frames"] = frames;
    o["wins_a"] = winsA;
    o["wins_b"] = winsB;
    o["ties"] = ties;
    o["tie_mm"] = kTieMm;
    o["mean_corrected_rms_a_mm"] = meanA;
    o["mean_corrected_rms_b_mm"] = meanB;
    o["mean_difference_mm"] = meanDifferenceMm;
    o["ci95_low_mm"] = ciLowMm;
    o["ci95_high_mm"] = ciHighMm;
    o["bootstrap_resamples"] = resamples;
    return o;
}

} // namespace tofmpi
