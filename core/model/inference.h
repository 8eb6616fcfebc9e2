#pragma once
/// @file inference.h
/// Depth in and out of the FPN: the input is the depth in all three channels divided by the
/// input's maximum (the reference code divides by the ground truth's maximum, which is not
/// known at inference; see paper-code.md 9.5), invalid pixels are 0 and stay 0 in the output
/// (the mask is applied per sample), and the output is scaled back to millimetres.
///
/// A depth+ab model (ModelInput::DepthAb) takes [d, d, a]: channel 2 is the active brightness
/// as an albedo proxy, a = min(1, AB d^2 / q99), q99 the 99th percentile of AB d^2 over the
/// valid pixels, 0 where the depth is invalid. Multipath depends on the albedos of the surfaces
/// (the physical MPI model), which AB d^2 shows up to the light's falloff with incidence; the
/// percentile makes it independent of exposure and of the camera's AB units.
/// app/tools/tofmpi-fpn.py's make_input builds the same tensor in PyTorch.

#include "model/fpn.h"
#include "model/model_metadata.h"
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

/// The input of a model that takes `input`: normalizeDepth, and for DepthAb the AB channel
/// above from `ab` (CV_16UC1 or CV_32FC1, the depth's size). Throws Error(InvalidInput) naming
/// `context` when a depth+ab input has no AB image, one of another size, or no valid AB.
NormalizedDepth normalizeInput(const cv::Mat& depthMm, const cv::Mat& ab, ModelInput input,
                               const std::string& context);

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
/// The same with a model of any kind (tofmpi or TorchScript); `ab` is the frame's active
/// brightness, needed by a depth+ab model (an error naming `context` without it).
cv::Mat correctDepth(CorrectionModel& model, const cv::Mat& depthMm, const cv::Mat& ab, const std::string& context);
struct Frame;
/// correctDepth on a frame's depth and AB (frameContext names it in errors).
cv::Mat correctFrame(CorrectionModel& model, const Frame& frame);

} // namespace tofmpi
