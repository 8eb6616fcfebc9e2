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
/// For small errors the bracket is about -(lossX + lossY + lossZ). Batches are supported (the
/// reference code uses sample 0 only): the loss is the mean of the per-sample losses.

#include "geometry/cloud.h"

#include <torch/torch.h>

#include <string>

namespace tofmpi {

enum class LossVariant { Paper, Reference, L1 };
std::string lossVariantName(LossVariant v);
LossVariant parseLossVariant(const std::string& text);

struct LossParams {
    double scale = 1e5; ///< s (the paper: 100000)
    LossVariant variant = LossVariant::Paper;
    /// Throws Error(Usage) for a non-finite or non-positive scale.
    void validate() const;
};

/// The camera rays as tensors [H, W] (float): X = x Z, Y = y Z, Z = depth * s.
struct RayTensors {
    torch::Tensor x, y, s;
    static RayTensors from(const RayTable& rays);
};

/// pred and gt: [B, 1, H, W] normalized depth; returns a scalar tensor (differentiable in pred).
torch::Tensor planarLoss(const torch::Tensor& pred, const torch::Tensor& gt, const RayTensors& rays,
                         const LossParams& params);

} // namespace tofmpi
