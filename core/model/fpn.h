#pragma once
/// @file fpn.h
/// The paper's Feature Pyramid Network for depth correction, as the reference code builds it
/// (MDF/model_fpn.py, class I2D; see shared/reference/paper-code.md section 4):
///  - bottom-up: a ResNet (18, 34, 50 or 101; the paper uses 101), layer0 = conv1 + BN + ReLU +
///    max pool, c2..c5 its four stages; no ImageNet normalization;
///  - top-down: 1x1 laterals to 256 channels, bilinear upsample-add, 3x3 smoothing (no
///    activation) giving p4, p3, p2;
///  - head: per level two 3x3 convs (256->256->128, ReLU each, separate weights per level),
///    PixelShuffle up-sampling of p5, p4, p3 by 8, 4, 2 (3x3 conv to 128 r^2, shuffle, ReLU),
///    everything resized bilinearly to p2 and concatenated (512), 3x3 512->128 + ReLU,
///    3x3 128->1 + Sigmoid, bilinear x4 (align_corners false).
/// Inputs are padded to a multiple of 32 (replicating the border) and the output is cropped
/// back, so any camera size works; the reference code needs H, W divisible by 4.

#include "model/model_metadata.h"

#include <torch/torch.h>

#include <string>

namespace tofmpi {

/// What the head outputs. `Reference` is the paper's (Sigmoid depth at a quarter of the
/// resolution, bilinear x4). `Residual` is tofmpi's own (not in the paper): the same head without
/// the Sigmoid predicts a correction, zero at the start, that is upsampled and refined at full
/// resolution by three small 3x3 convolutions over [the depth's local detail (depth minus its
/// 3x3 and 5x5 means), coarse correction, valid mask], and added to the input depth:
/// out = d + residualScale * tanh(coarse + refine). A raw frame is then the starting point: the net
/// learns the MPI bending and the smoothing of noise, not depth to 0.1 %.
/// The coarse correction is upsampled bilinearly, or depth-guided (FpnConfig::upsampling):
/// depthGuidedUpsample, the refinement kept off depth steps (kDetailBound) and also fed the
/// depth's relativeGradient (6 inputs). Bilinear upsampling hands a box's correction on to the
/// wall pixels beside it, and the refinement, fed the detail of a depth step, moved them by
/// 45-150 mm there.
enum class OutputHead { Reference, Residual };
std::string outputHeadName(OutputHead h);
/// "reference" or "residual"; throws Error(Usage) for anything else.
OutputHead parseOutputHead(const std::string& text);

struct FpnConfig {
    int backbone = 18; ///< ResNet depth: 18, 34, 50 or 101
    OutputHead head = OutputHead::Reference;
    /// Residual head: the correction's bound in normalized depth (1 = the frame's maximum depth),
    /// stored in model files. kLegacyResidualScale is that of the files written before it was an
    /// option (tanh x 2 %: 100 mm at 5 m, less than physical multipath on a dark floor needs);
    /// kDefaultResidualScale new models' (measured in README "Training on physical multipath").
    double residualScale = kDefaultResidualScale;
    /// Residual head: how the coarse correction is upsampled (stored in model files; absent =
    /// bilinear, as every file written before it was an option).
    Upsampling upsampling = Upsampling::Bilinear;
    static constexpr double kLegacyResidualScale = tofmpi::kLegacyResidualScale;
    static constexpr double kDefaultResidualScale = 0.08;
    static constexpr double kMaxResidualScale = tofmpi::kMaxResidualScale;
    /// Residual head: the unit of the local detail fed to the refinement (~ the sensor noise).
    static constexpr double kDetailScale = 0.002;
    /// Depth-guided head: the refinement sees the local detail bounded to +-kDetailBound units
    /// (soft, by tanh) and is weighted by exp(-(|detail| / kDetailBound)^2): off where the
    /// 3x3 or 5x5 windows anywhere in its own 7x7 field (the refinement's) hold a depth step of
    /// more than ~2 % of the frame's maximum depth, full on smooth surfaces.
    static constexpr double kDetailBound = 8;
    /// Depth-guided head: the refinement also sees the depth's relativeGradient, bounded (by
    /// tanh) to +-kGradientBound units of kGradientSigma.
    static constexpr double kGradientBound = 4;

    /// A residual head bounded otherwise than the files written before the bound was stored: such
    /// a model and its checkpoints get a file format that an older tofmpi refuses.
    bool hasNewBound() const { return head == OutputHead::Residual && residualScale != kLegacyResidualScale; }
    /// A residual head with depth-guided upsampling: a file format that an older tofmpi refuses.
    bool isGuided() const { return head == OutputHead::Residual && upsampling == Upsampling::DepthGuided; }
    /// Throws Error(Usage) for an unsupported backbone or a residual scale outside (0, kMaxResidualScale].
    void validate() const;
};

class FpnImpl : public torch::nn::Module {
public:
    explicit FpnImpl(const FpnConfig& config = {});
    /// x: [B, 3, H, W] (any H, W >= 1), values in [0, 1]; returns [B, 1, H, W] (in (0, 1) for
    /// the reference head; the input depth plus a correction for the residual head).
    torch::Tensor forward(const torch::Tensor& x);
    const FpnConfig& config() const { return config_; }

private:
    torch::Tensor forwardPadded(const torch::Tensor& x); // H, W multiples of 32

    FpnConfig config_;
    torch::nn::Sequential layer0{nullptr}, layer1{nullptr}, layer2{nullptr}, layer3{nullptr},
        layer4{nullptr};
    torch::nn::Conv2d toplayer{nullptr}, latlayer1{nullptr}, latlayer2{nullptr}, latlayer3{nullptr};
    torch::nn::Conv2d smooth1{nullptr}, smooth2{nullptr}, smooth3{nullptr};
    torch::nn::Sequential agg1{nullptr}, agg2{nullptr}, agg3{nullptr}, agg4{nullptr};
    torch::nn::Sequential up1{nullptr}, up2{nullptr}, up3{nullptr};
    torch::nn::Sequential predict1{nullptr}, predict2{nullptr};
    torch::nn::Sequential refine{nullptr}; ///< residual head only
};
TORCH_MODULE(Fpn);

/// Upsamples `coarse` [B, C, h, w] by 4 to `depth`'s [B, 1, 4h, 4w] (normalized depth, 0 =
/// invalid) as a joint bilateral upsampling: each pixel averages the 3x3 coarse cells around
/// its own with bilinear (tent) weights times exp(-((d - D) / (kGuideSigma d))^2), D a cell's
/// mean valid depth, so that a cell across a depth step (a box before a wall) hardly counts.
/// Cells without a valid pixel and pixels without depth keep a small weight (1e-4) and the
/// tent, so every pixel gets a value. Where the depth is smooth it is close to bilinear.
/// Each weight is also multiplied by exp(-|g - G|^2), g the pixel's relativeGradient and G the
/// cell's mean over its reliable pixels (where both are known), so that at a concave corner (a
/// wall's foot on the floor, no depth step) each side keeps its own correction too.
torch::Tensor depthGuidedUpsample(const torch::Tensor& coarse, const torch::Tensor& depth);
/// The depth-guided upsampling's width: 3 % of a pixel's depth (a box 10 % nearer than the
/// wall behind it weighs e^-11 of the wall's cells).
constexpr double kGuideSigma = 0.03;
/// The depth's relative gradient (3x3 Sobel / depth, per pixel), in units of kGradientSigma:
/// on tofmpi's 320x240 rooms a wall's is ~0.2 (median) and a floor's ~0.9. Per pixel, as the
/// rest of the network is, so that a training crop sees what the whole frame shows.
constexpr double kGradientSigma = 0.0067;
/// The relativeGradient of a depth [B, 1, H, W], each field of its size.
struct DepthGradient {
    torch::Tensor gx, gy; ///< along the columns and the rows (0 where not reliable)
    torch::Tensor reliable; ///< 1 where known: the 3x3 window valid, its range under 2 kGuideSigma of the depth
};
/// depth [B, 1, H, W] (0 = invalid) -> its DepthGradient.
DepthGradient relativeGradient(const torch::Tensor& depth);
/// depthGuidedUpsample with the depth's relativeGradient already computed (refused unless it
/// has the depth's size).
torch::Tensor depthGuidedUpsample(const torch::Tensor& coarse, const torch::Tensor& depth,
                                  const DepthGradient& gradient);

/// Number of trainable parameters.
std::int64_t parameterCount(torch::nn::Module& module);

/// The device the model commands run on: "auto" (CUDA when the libtorch in use has it and a
/// GPU is present, else the CPU), "cpu" or "cuda". Throws Error(Usage) for another name, or for
/// "cuda" with a libtorch or machine without CUDA (Debian's libtorch is CPU-only).
torch::Device modelDevice(const std::string& name = "auto");
/// The device of a module's parameters (the CPU for a module without any).
torch::Device deviceOf(torch::nn::Module& module);

/// A copy of `model` for inference in bfloat16 (weights and activations; eval mode,
/// channels-last weights). The input stays float: forward takes and returns float, and the
/// residual head adds its correction to the float input depth. On a CPU with native bfloat16
/// (cpuHasNativeBFloat16) the convolutions run about twice as fast; the network's output is
/// rounded to about 3 significant digits (see CorrectionModel::setPrecision).
Fpn bfloat16Copy(Fpn& model);
/// Whether this CPU computes bfloat16 natively (AVX512_BF16, which the AMX CPUs have too):
/// without it oneDNN emulates bfloat16, slower than float.
bool cpuHasNativeBFloat16();

/// Stores the 4-D weights (convolutions) channels-last (NHWC) for inference: with an NHWC input
/// oneDNN's convolutions skip their layout conversions (640x480 resnet18, 2 threads: ~570 vs
/// ~640-850 ms in eager PyTorch on this machine). The output is the same up to float rounding.
void useChannelsLast(torch::nn::Module& module);

} // namespace tofmpi
