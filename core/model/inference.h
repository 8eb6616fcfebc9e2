#pragma once
/// @file inference.h
/// Depth in and out of the FPN: the input is the depth in all three channels divided by the
/// input's maximum (the reference code divides by the ground truth's maximum, which is not
/// known at inference; see paper-code.md 9.5), invalid pixels are 0 and stay 0 in the output
/// (the mask is applied per sample), and the output is scaled back to millimetres.

#include "model/fpn.h"
#include "model/process.h" // flushDenormals

#include <opencv2/core/mat.hpp>

#include <functional>
#include <vector>

namespace tofmpi {

struct NormalizedDepth {
    torch::Tensor input; ///< [1, 3, H, W] float, depth / scaleMm, 0 where invalid
    torch::Tensor mask;  ///< [1, 1, H, W] float, 1 where the depth is valid
    float scaleMm = 1;   ///< the input maximum (mm)
};

/// Normalizes a CV_32FC1 (or CV_16UC1) depth image in mm. Throws Error(InvalidInput) naming
/// `context` when it has no valid pixel.
NormalizedDepth normalizeDepth(const cv::Mat& depthMm, const std::string& context);

/// The same normalization applied to another image (a ground truth): depth / scaleMm.
torch::Tensor normalizeLike(const cv::Mat& depthMm, float scaleMm);

/// `forward` of a single input [1, 3, H, W] in eval mode. libtorch 1.13 on the CPU runs a
/// batch-1 3x3 convolution whose input holds at most 20480 values with its native im2col
/// kernel instead of oneDNN (ConvParams::use_mkldnn); on the FPN's 1/32 and 1/16 levels of
/// frames up to ~400x300 that made inference 3-6x slower (577 vs 96 ms a 160x128 frame,
/// resnet18). Such inputs run as a batch of two copies, whose first output is exactly the
/// batch-1 output; larger ones run as they are.
torch::Tensor forwardSingle(const std::function<torch::Tensor(const torch::Tensor&)>& forward, const torch::Tensor& x);

/// Runs the model (inference mode, eval) on one depth image and returns the corrected depth,
/// CV_32FC1 mm, 0 where the input was invalid.
cv::Mat correctDepth(Fpn& model, const cv::Mat& depthMm, const std::string& context);
class CorrectionModel;
/// The same with a model of any kind (tofmpi or TorchScript).
cv::Mat correctDepth(CorrectionModel& model, const cv::Mat& depthMm, const std::string& context);

} // namespace tofmpi
