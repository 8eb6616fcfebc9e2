#pragma once
/// @file model_scan.h
/// How a correction model does on every frame of a reviewed recording, for triage: the
/// model's corrected depth against the frame's ground truth made with its own parameters
/// (ReviewProject::paramsFor), kept per frame and model as a ModelError (project.h). The
/// studio fills its "Model" column with it on a background worker while a model is loaded;
/// `tofmpi eval --model M --review REC` does the same headless.
///
/// The numbers (mm, along the depth): the RMS of corrected - ground truth over the ground
/// truth's floor (its floorMask, valid in the correction), the same for the raw depth over the
/// same pixels (what the model has to remove), and corrected - ground truth over every pixel
/// valid in both. A large floor value on a frame whose raw value is small says the model
/// distorts it; a large one beside a large raw value, that it missed the multipath there (or
/// that the ground truth is wrong: both need a look).
///
/// The model is given as a function (libtorch stays out of core/review). A frame whose model
/// error was made with the same model file (modelFingerprint) and the frame's current
/// parameters is not measured again.

#include "common/cancel.h"
#include "review/project.h"
#include "review/quality_scan.h"

#include <opencv2/core/mat.hpp>

#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

struct Frame;
struct GroundTruthResult;

/// A model file's identity in projects: 16 hex digits of hashRecordingFile (SHA-256 of the
/// file, sampled beyond 64 MiB). Throws Error(InvalidInput) naming an unreadable file.
std::string modelFingerprint(const std::string& modelPath);
/// What model errors are kept under: the file's fingerprint, with ":bf16" for a model run in
/// bfloat16 (its numbers differ from the same weights' in float).
std::string modelErrorKey(const std::string& fingerprint, bool bfloat16);

/// The model error kept for frame `index` and `model` (a modelFingerprint), or null.
const ModelError* modelErrorOf(const ReviewProject& project, int index, const std::string& model);
/// The same, only when it was made with the frame's current parameters.
const ModelError* currentModelError(const ReviewProject& project, int index, const std::string& model);

/// The frames of `project` whose error for `model` is missing or stale, or all with `all`.
std::vector<QualityScanItem> modelScanItems(const ReviewProject& project, const std::string& model, bool all = false);

/// Measures a correction (CV_32FC1 mm, 0 invalid) of `frame` against its ground truth. The
/// result names `model` and the ground truth's parameters; a correction of another size is an
/// invalid result saying so.
ModelError measureModelError(const Frame& frame, const GroundTruthResult& groundTruth, const cv::Mat& corrected,
                             const std::string& model);

/// Runs a model on a frame: the corrected depth, CV_32FC1 mm. Throws on failure.
using FrameCorrector = std::function<cv::Mat(const Frame&)>;

struct ModelScanParams {
    std::vector<QualityScanItem> items; ///< the frames, in this order, with their parameters
    std::string model;                  ///< the key the errors are kept under (modelErrorKey)
    /// Throws Error(Usage) naming the bad value.
    void validate(int frameCount) const;
};

struct ModelScanReport {
    int measured = 0; ///< frames with a model error
    int failed = 0;   ///< frames without (unreadable, no ground truth, the model failed)
    bool cancelled = false;
    double seconds = 0;
    std::string error; ///< why a scan that could not run stopped (set by the studio's scanner)
};

/// Measures the items one after another on the calling thread (a forward pass uses the
/// model's own thread team, which takes the calling thread's scheduling: a thread of its own
/// lowered with lowerCurrentThreadPriority() runs the whole scan at idle priority): reads the frame, makes its ground truth, runs `correct`, measures.
/// `done(frame, error)` after each; a frame that fails gets an invalid ModelError naming the
/// frame and the reason and the scan goes on. `cancelled` is polled between frames and inside
/// the engine (not inside a forward pass). Throws Error(Usage) for bad parameters.
ModelScanReport scanModelErrors(const Recording& recording, const ModelScanParams& params,
                                const FrameCorrector& correct,
                                const std::function<void(int frame, const ModelError& error)>& done,
                                const CancelCheck& cancelled = {});

} // namespace tofmpi
