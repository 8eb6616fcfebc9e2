#pragma once
/// @file evaluate.h
/// `tofmpi eval`: how a correction model does on frames it was not trained on.
/// - On synthetic frames (`--synthetic N`, scenes drawn from a seed other than the training's,
///   training.h's SyntheticSetParams), the exact geometry is known: the floor's RMS error
///   against the truth (mm, along the ray, over the floor pixels valid in the measured depth)
///   is reported for the raw depth, the engine's ground truth (robust mode, told the pitch;
///   with physical multipath also the physical mode's) and the model's correction, and the
///   walls' RMS raw and corrected (the walls' pixels valid in both).
/// - On a reference-layout dataset (`--dataset DIR`, its test split), the ground truth is the
///   reference: the RMS of raw and corrected against it, over all valid pixels and over the
///   pixels the ground truth rectified.
/// Both give the curvature gradient (equation 5) of raw, ground truth and corrected per frame,
/// their histograms, and per-frame inference time. A frame that fails is reported and skipped.
/// The three are measured on one pixel set (see frame_curvature.h): the engine's floor pixels
/// (synthetic), or the ground truth's rectified floor, the pixels within 2 mm of its largest
/// plane (dataset), valid in all three images.

#include "metrics/curvature.h"
#include "synth/synth.h"

#include <QJsonObject>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace tofmpi {

class CorrectionModel;

struct EvalParams {
    int synthetic = 0;               ///< > 0: this many synthetic frames (else `dataset`)
    std::string dataset;             ///< a reference-layout folder (its test split)
    int width = 320, height = 240;   ///< synthetic frame size
    std::uint64_t seed = 1000;       ///< synthetic scenes (use another than the training's)
    MpiModel mpiModel = MpiModel::Heuristic; ///< synthetic frames' multipath
    int bins = 10;                   ///< histogram bins over [0, 1]
    CurvatureParams curvature;
    /// Throws Error(Usage) naming the bad value.
    void validate() const;
};

struct FrameEvaluation {
    static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    int index = -1;
    std::string name;                ///< the dataset PNG, or "synthetic N"
    std::string error;               ///< non-empty: the frame failed (and the rest is unset)
    std::size_t pixels = 0;          ///< pixels the RMS values are taken over (floor or changed)
    double rawRmsMm = kNone, groundTruthRmsMm = kNone, correctedRmsMm = kNone; ///< against the reference
    double physicalGroundTruthRmsMm = kNone; ///< synthetic, physical MPI: the physical mode's floor
    std::string physicalError;       ///< non-empty: the physical mode gave no ground truth (why)
    double rawAllRmsMm = kNone, correctedAllRmsMm = kNone; ///< dataset: over all valid pixels
    double rawWallRmsMm = kNone, correctedWallRmsMm = kNone; ///< synthetic: the walls against the truth
    std::size_t wallPixels = 0;
    double rawCg = kNone, groundTruthCg = kNone, correctedCg = kNone;
    std::size_t cgPixels = 0;        ///< pixels the three curvature gradients are measured on (floor region)
    std::string cgError;             ///< non-empty: no curvature gradient (the reason)
    double inferenceMs = kNone;
};

struct EvaluationReport {
    std::string source;              ///< description of the frames
    std::string reference;           ///< "synthetic truth" or "ground truth"
    std::string model;               ///< the model's description
    std::vector<FrameEvaluation> frames;
    int failed = 0;
    double meanRawRmsMm = 0, meanGroundTruthRmsMm = 0, meanCorrectedRmsMm = 0;
    double meanPhysicalGroundTruthRmsMm = 0;        ///< NaN without physical frames
    double meanRawWallRmsMm = 0, meanCorrectedWallRmsMm = 0; ///< NaN without walls (datasets)
    double reduction = 0;            ///< 1 - corrected / raw (of the mean RMS): 0.3 = 30 % lower
    double meanInferenceMs = 0;
    Histogram rawCg, groundTruthCg, correctedCg;
    CurvatureParams curvature;       ///< how the curvature gradients were measured
    QJsonObject toJson() const;
};

/// Runs the model on the frames `params` describes; `progress(done, total)` after each frame.
/// Throws Error for bad parameters or an unreadable dataset; single bad frames are reported.
EvaluationReport evaluateModel(CorrectionModel& model, const EvalParams& params,
                               const std::function<void(int done, int total)>& progress = {});

/// The same for several models on the same frames, one report each in order (the pointers must
/// not be null): every synthetic frame is rendered and its ground truths made once (a dataset
/// pair read once), then every model runs on it. A frame
/// that fails for one model only (a depth+ab model on a dataset frame without AB) fails in
/// that model's report.
std::vector<EvaluationReport> evaluateModels(const std::vector<CorrectionModel*>& models, const EvalParams& params,
                                             const std::function<void(int done, int total)>& progress = {});

} // namespace tofmpi
