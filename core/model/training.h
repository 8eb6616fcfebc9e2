#pragma once
/// @file training.h
/// Training the FPN with the 3D loss, as the reference code does it (paper-code.md 5) with its
/// quirks made explicit: Adam (0.9, 0.999, eps 1e-8) with L2 weight decay 4e-5 on every
/// parameter, lr 1e-4 divided by 10 every `lrStep` epochs (the reference's effective schedule),
/// shuffled batches, a validation split, checkpoints every N epochs, resumable. The target is
/// the ground truth the tool makes (GT-supervised, as the paper describes).

#include "groundtruth/params.h"
#include "io/frame.h"
#include "model/fpn.h"
#include "model/loss.h"
#include "model/model_metadata.h"
#include "synth/synth.h"

#include <QJsonObject>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

struct TrainParams {
    int backbone = 18;
    OutputHead head = OutputHead::Reference; ///< reference (the paper's) or residual (tofmpi's)
    /// Residual head: the correction's bound, a fraction of the frame's maximum depth (fpn.h).
    double residualScale = FpnConfig::kDefaultResidualScale;
    Upsampling upsampling = Upsampling::Bilinear; ///< residual head: how its correction is upsampled
    int epochs = 25;
    int batch = 2;             ///< batch 1 is ~4x slower a frame on the CPU (inference.cpp)
    double lr = 1e-4;
    int lrStep = 6;            ///< lr x 0.1 every lrStep epochs (0 = constant)
    double weightDecay = 4e-5; ///< Adam L2 (not AdamW)
    double clipGradNorm = 0;   ///< clip the gradients' total L2 norm to this (0 = off, as the reference)
    std::uint64_t seed = 1;
    int checkpointEvery = 4;   ///< epochs (0 = only the final model)
    /// > 0: stop after the epoch past which the next one would not end within this many minutes
    /// of the start of training (the model is written as after the last epoch; 0 = no limit).
    double maxMinutes = 0;
    /// > 0: every batch trains on a random crop of this size (one for the batch, the camera's
    /// rays cropped with it), so that a step costs a fraction of a whole frame and the frames
    /// are seen in varied windows; validation uses whole frames. 0: whole frames.
    int cropWidth = 0, cropHeight = 0;
    int threads = 2;
    std::string device = "auto"; ///< auto (CUDA when available), cpu or cuda
    ModelInput input = ModelInput::Depth; ///< what the model sees (the dataset must hold it)
    LossParams loss;
    /// The network these parameters train.
    FpnConfig fpn() const { return FpnConfig{backbone, head, residualScale, upsampling}; }
    /// Throws Error(Usage) naming the bad value.
    void validate() const;
};

/// One training sample: normalized input, its mask and the normalized ground truth.
struct Sample {
    torch::Tensor input;  ///< [1, 3, H, W]
    torch::Tensor mask;   ///< [1, 1, H, W]
    torch::Tensor target; ///< [1, 1, H, W]
    float scaleMm = 1;
    int index = -1;       ///< frame number in its source
};

struct Dataset {
    std::vector<Sample> train, validation;
    RayTensors rays;      ///< one camera for the whole set
    CameraModel camera;
    ModelInput input = ModelInput::Depth; ///< what the samples' inputs hold
    QJsonObject summary;  ///< source, frame counts, size... (stored with the model)
};

/// What a synthetic frame's training target is: the exact geometry the renderer knows (the
/// default: walls and boxes are corrected too), or the engine's ground truth (the floor
/// rectified, everything else raw), as a curated dataset's.
enum class SyntheticTarget { Truth, GroundTruth };
const char* syntheticTargetName(SyntheticTarget t); ///< "truth" or "gt"
/// "truth" or "gt"; throws Error(Usage) naming the value.
SyntheticTarget parseSyntheticTarget(const std::string& text);

/// A set of synthetic frames for training or evaluation. Each frame is its own room, drawn from
/// `seed`: pitch 0-45 deg, camera 0.5-1.4 m high and yawed -10..10 deg, room 3-6 m wide with the
/// back wall 2.5-5 m ahead, 0-3 boxes; heuristic MPI of 20-70 mm, or the physical model with the
/// floor's albedo 0.15-0.6, the walls' 0.4-0.9, the ceiling's 0.5-0.9 and the boxes' 0.2-0.8.
/// Another seed gives other rooms: that is how `tofmpi eval --synthetic` holds frames out.
struct SyntheticSetParams {
    int count = 0;
    int width = 320, height = 240;
    std::uint64_t seed = 1;
    MpiModel mpiModel = MpiModel::Heuristic;
    SyntheticTarget target = SyntheticTarget::Truth;
    int validationEvery = 3; ///< every K-th frame is held out for validation (0: none)
    /// When valid: the frames are rendered through this camera (a real sensor's intrinsics,
    /// distortion, depth kind and size; width and height are then ignored), so that they can
    /// be trained on beside a dataset of that camera (appendDataset).
    CameraModel camera;
    /// Throws Error(Usage) naming the bad value.
    void validate() const;
};

/// The scenes of a synthetic set (single-frame tofmpi synth recordings).
std::vector<SynthParams> syntheticScenes(const SyntheticSetParams& set);
/// One of those scenes rendered, as the frame (number `index`) the engine and the model take,
/// with the engine parameters used on it: the rig's pitch as the floor axis (as a curator sets
/// it), a 100 mm loose threshold and a minimum inlier count scaled to the frame size.
struct SyntheticFrame {
    SynthFrame rendered;           ///< with the truth (exact depth, labels)
    Frame frame;
    GroundTruthParams groundTruth;
};
SyntheticFrame syntheticFrame(const SynthParams& scene, int index);

/// The frames of a synthetic set with their targets (the exact geometry, or the engine's ground
/// truth, in which case frames whose ground truth fails are skipped), the inputs made for
/// `input`, every `validationEvery`-th frame held out (the reference splits 2:1: every 3rd).
Dataset makeSyntheticDataset(const SyntheticSetParams& set, ModelInput input = ModelInput::Depth,
                             const std::function<void(int done, int total)>& progress = {});

/// Adds `extra`'s samples (training and validation) to `into`, e.g. synthetic frames to a curated
/// dataset; its summary goes to into.summary["added"]. Throws Error(Usage) when the two differ
/// in camera (the loss has one set of rays) or in input.
void appendDataset(Dataset& into, Dataset&& extra);

/// A dataset on disk in the reference code's layout (paper-code.md 3): `DIR/combined_ddd/train`
/// and `DIR/combined_ddd/test` with 3-channel 16-bit depth PNGs (mm in every channel),
/// `DIR/depth_gt/train` and `DIR/depth_gt/test` with the 1-channel 16-bit ground truth of the same
/// names, and `DIR/camera.json` (tofmpi's camera sidecar: the loss needs the intrinsics). "test"
/// is the validation set. A depth+ab `input` needs `DIR/ab/{train,test}` (1-channel 16-bit AB
/// of the same names, which export-dataset writes from recordings with AB). Throws
/// Error(InvalidInput) naming the file or folder at fault.
Dataset loadReferenceDataset(const std::string& dir, ModelInput input = ModelInput::Depth,
                             const std::function<void(int done, int total)>& progress = {});

/// One input / ground-truth pair of a reference-layout dataset (`name` is the PNG's name) and
/// its AB image (empty when the dataset has none for it).
struct DatasetFiles {
    std::string input, groundTruth, name, ab;
};
/// The pairs of one split ("train" or "test"), sorted by name; throws Error(InvalidInput) when
/// a folder is missing or the two folders do not hold the same names.
std::vector<DatasetFiles> listReferenceSplit(const std::string& dir, const std::string& split);
/// DIR/camera.json; throws Error(InvalidInput) naming it when missing or invalid.
CameraModel readDatasetCamera(const std::string& dir);
/// Reads a pair: the depth (channel 0 of the input, CV_16UC1 mm) and the ground truth, checked
/// against each other and the camera's size, and the AB image when `ab` is given (an error when
/// the dataset has none for the pair); throws Error(InvalidInput) naming the file.
void readDatasetPair(const DatasetFiles& files, const CameraModel& camera, cv::Mat& depth, cv::Mat& groundTruth,
                     cv::Mat* ab = nullptr);

struct EpochStats {
    int epoch = 0;
    double trainLoss = 0, validationLoss = 0, lr = 0, seconds = 0;
};

struct TrainProgress {
    int epoch = 0, epochs = 0;
    int step = 0, steps = 0;   ///< within the epoch
    double loss = 0;           ///< running mean of the epoch
    double elapsedS = 0, remainingS = 0;
};

/// Ends a training run early; both are polled after every step (they may read flags set by
/// another thread or a signal handler).
struct TrainControl {
    /// True: abandon the run after the current step. The weights as they stand and the
    /// optimizer go to OUT.ckpt, which counts the epochs finished before (resuming it repeats
    /// the interrupted epoch); no model is written, and trainModel throws Cancelled.
    std::function<bool()> cancel;
    /// True: finish the current epoch, then end as the time limit does (the model is written,
    /// and its metadata says who stopped it after which epoch).
    std::function<bool()> stop;
};

/// Trains (or resumes from `resume`, a checkpoint written by this function) and writes the
/// model to `out`; checkpoints go to `out` + ".epochN.ckpt". `log` receives each epoch's stats
/// (when resuming, first those of the checkpoint's epochs, so a log written from it is complete).
std::vector<EpochStats> trainModel(const Dataset& data, const TrainParams& params, const std::string& out,
                                   const std::string& resume = {},
                                   const std::function<void(const TrainProgress&)>& progress = {},
                                   const std::function<void(const EpochStats&)>& log = {},
                                   const TrainControl& control = {});

/// The learning rate of an epoch (0-based): lr * 0.1^(epoch / lrStep).
double learningRateAt(const TrainParams& params, int epoch);

} // namespace tofmpi
