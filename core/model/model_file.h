#pragma once
/// @file model_file.h
/// tofmpi model files: the FPN's weights (torch::serialize archive) with their metadata
/// (architecture, backbone, normalization, training summary, tool version) as JSON inside
/// the archive. Written atomically; loading checks the metadata and reports, naming the file,
/// anything that does not match (not a model, another architecture, a newer version, weights
/// of another shape).

#include "model/fpn.h"
#include "model/model_metadata.h"

#include <torch/script.h>

#include <QJsonObject>

#include <string>

namespace tofmpi {

struct ModelInfo {
    /// 2: the residual head, 3: the depth+ab input, 4: a residual bound other than 2 %, 5: the
    /// first depth-guided head (refused since: model_metadata.cpp), 6: the depth-guided head
    /// of fpn.h (a file is written with the lowest version that has its features, so that a
    /// tofmpi that knows them reads it, and an older one refuses what it does not know).
    static constexpr int kFormatVersion = 6;
    FpnConfig fpn;
    ModelInput input = ModelInput::Depth;    ///< what the model sees (inference.h)
    std::string normalization = "input-max"; ///< depth / the input's maximum
    QJsonObject training;                    ///< data, epochs, losses... (free form)
    std::string toolVersion;                 ///< filled by saveModel
};

/// Writes `model` with `info` to `path` (through a temporary file); throws Error(Output).
void saveModel(const std::string& path, Fpn& model, ModelInfo info);

struct LoadedModel {
    Fpn model{nullptr};
    ModelInfo info;
};
/// Reads a model file, or the model inside a training checkpoint (OUT.ckpt, OUT.epochN.ckpt);
/// throws Error(InvalidInput) naming the file and the problem.
LoadedModel loadModel(const std::string& path);

/// Copies a PyTorch state dict into `model`: a `torch.save(model.state_dict())` file of the
/// reference I2D (or of app/tools/tofmpi-fpn.py's), or a dict holding one under "model" /
/// "state_dict"; DataParallel's "module." prefix is dropped. Throws Error(InvalidInput) naming
/// the file and the first missing, unexpected or mis-shaped tensor.
void loadStateDict(Fpn& model, const std::string& path);

/// The arithmetic a model runs in. BFloat16 runs the network in bfloat16 on a CPU that has it
/// natively (about twice as fast at 640x480 as float); residual-head tofmpi models only, whose
/// output is the float input depth plus the network's correction.
enum class InferencePrecision { Float32, BFloat16 };
std::string inferencePrecisionName(InferencePrecision p); ///< "fp32" or "bf16"
/// "fp32" or "bf16"; throws Error(Usage) for anything else.
InferencePrecision parseInferencePrecision(const std::string& text);

/// A correction model of any kind the tool runs: its own model files, or TorchScript
/// (torch.jit.trace / script of the reference FPN, see app/tools/tofmpi-fpn.py).
class CorrectionModel {
public:
    /// Loads `path`, whatever its kind, onto `device` (modelDevice(): CUDA when available);
    /// throws Error(InvalidInput) naming the file.
    static CorrectionModel load(const std::string& path, const torch::Device& device = modelDevice());
    const torch::Device& device() const { return device_; }
    /// What the model takes (TorchScript files: depth).
    ModelInput input() const { return info_.input; }
    /// [B, 3, H, W] normalized input -> [B, 1, H, W] in (0, 1), on the CPU whatever the model's
    /// device; any H, W (padded to a multiple of 32 and cropped back for TorchScript models too).
    torch::Tensor forward(const torch::Tensor& x);
    /// Float32 (the default) or BFloat16. BFloat16 throws Error(Usage) saying why for a model
    /// that cannot take it: TorchScript, the reference head (its output is the depth itself,
    /// which bfloat16 would round by up to 0.4%), a model on CUDA, or a CPU without native bfloat16.
    void setPrecision(InferencePrecision precision);
    InferencePrecision precision() const { return precision_; }
    /// "resnet18 FPN (tofmpi model)", "resnet18 FPN (tofmpi checkpoint, epoch 5)" or
    /// "TorchScript"; ", bf16" is added when it runs in bfloat16.
    std::string description() const;
    bool isTorchScript() const { return script_ != nullptr; }
    const ModelInfo& info() const { return info_; }

private:
    Fpn fpn_{nullptr};
    Fpn low_{nullptr}; ///< fpn_'s bfloat16 copy, when precision_ is BFloat16
    InferencePrecision precision_ = InferencePrecision::Float32;
    std::shared_ptr<torch::jit::Module> script_;
    ModelInfo info_;
    torch::Device device_{torch::kCPU};
};

} // namespace tofmpi
