#pragma once
/// @file loss.h
/// The paper's 3D point-cloud loss (equation 6): prediction and ground truth, both normalized
/// depth, are back-projected with the frame's camera rays, and
///     loss = s * RMSE_log(z) * |3 - e^lossX - e^lossY - e^lossZ|
/// over the pixels valid (> 0) in both. Variants:
///  - Paper: lossX/Y/Z are the mean squared differences per axis (equations 3-5);
///  - Reference: the reference code (DDDDepthDiff) takes their square roots (RMSE per axis)
///    and multiplies the bracket by 10: s * RMSE_log * |10 (3 - e^rX - e^rY - e^rZ)|.
///  - L1 (tofmpi's, not in the paper): 100 x the mean 3D distance between predicted and true
///    points (in % of the frame's maximum depth). The paper's loss grows with about the cube of
///    the error, so frames with little multipath hardly count in a batch; L1 weighs every
///    millimetre alike, as the evaluation's RMS does. `scale` is not used.
///  - Relative (tofmpi's): the L1 distance divided by the raw input's own L1 distance to the
///    truth (plus kRelativeFloor): the share of the frame's error the correction leaves, 1 for
///    a correction that does nothing. Every frame (or crop) then counts alike, however little
///    multipath it has, so that making a nearly clean frame worse costs as much as failing to
///    correct a bad one. Needs the raw depth (planarLoss's `raw`). `scale` is not used.
///  - PixelRelative (tofmpi's): the same per pixel, the mean over the pixels of
///    |pred - truth| / (|raw - truth| + kPixelRelativeFloor): a pixel the raw depth has nearly
///    right (a wall with little multipath beside a floor with much) weighs up to 1 / floor, a
///    pixel far off 1 / its error. The floor (0.5 % of the frame's maximum depth, ~ the sensor
///    noise) keeps the noise from choosing the weights. Needs the raw depth; `scale` unused.
/// For small errors the bracket is about -(lossX + lossY + lossZ). Batches are supported (the
/// reference code uses sample 0 only): the loss is the mean of the per-sample losses.

#include "geometry/cloud.h"

#include <torch/torch.h>

#include <string>

namespace tofmpi {

enum class LossVariant { Paper, Reference, L1, Relative, PixelRelative };
std::string lossVariantName(LossVariant v);
LossVariant parseLossVariant(const std::string& text);

struct LossParams {
    /// Relative: added to the raw error (normalized depth: 0.1 % of the frame's maximum depth,
    /// below the sensor noise), so that an exactly right raw frame divides by no zero.
    static constexpr double kRelativeFloor = 1e-3;
    static constexpr double kPixelRelativeFloor = 5e-3; ///< PixelRelative's (normalized depth)
    double scale = 1e5; ///< s (the paper: 100000)
    LossVariant variant = LossVariant::Paper;
    /// Throws Error(Usage) for a non-finite or non-positive scale.
    void validate() const;
    /// Whether planarLoss needs the raw depth (Relative, PixelRelative).
    bool needsRaw() const { return variant == LossVariant::Relative || variant == LossVariant::PixelRelative; }
};

/// The camera rays as tensors [H, W] (float): X = x Z, Y = y Z, Z = depth * s.
struct RayTensors {
    torch::Tensor x, y, s;
    static RayTensors from(const RayTable& rays);
};

/// pred and gt: [B, 1, H, W] normalized depth; returns a scalar tensor (differentiable in pred).
/// raw: the input depth [B, 1, H, W] the prediction corrects, needed by (and only used by) the
/// Relative and PixelRelative variants (an error without it).
torch::Tensor planarLoss(const torch::Tensor& pred, const torch::Tensor& gt, const RayTensors& rays,
                         const LossParams& params, const torch::Tensor& raw = {});

} // namespace tofmpi
