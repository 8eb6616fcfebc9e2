#pragma once
/// @file model_file.h
/// tofmpi model files: the FPN's weights (torch::serialize archive) with their metadata
/// (architecture, backbone, normalization, training summary, tool version) as JSON inside
/// the archive. Written atomically; loading checks the metadata and reports, naming the file,
/// anything that does not match (not a model, another architecture, a newer version, weights
/// of another shape).

#include "model/fpn.h"

#include <torch/script.h>

#include <QJsonObject>

#include <string>

namespace tofmpi {

struct ModelInfo {
    static constexpr int kFormatVersion = 2; ///< 2: the residual head (reference-head files are still written as 1)
    FpnConfig fpn;
    std::string normalization = "input-max"; ///< depth / the input's maximum, all 3 channels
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

/// A correction model of any kind the tool runs: its own model files, or TorchScript
/// (torch.jit.trace / script of the reference FPN, see app/tools/tofmpi-fpn.py).
class CorrectionModel {
public:
    /// Loads `path`, whatever its kind, onto `device` (modelDevice(): CUDA when available);
    /// throws Error(InvalidInput) naming the file.
    static CorrectionModel load(const std::string& path, const torch::Device& device = modelDevice());
    const torch::Device& device() const { return device_; }
    /// [B, 3, H, W] normalized depth -> [B, 1, H, W] in (0, 1), on the CPU whatever the model's
    /// device; any H, W (padded to a multiple of 32 and cropped back for TorchScript models too).
    torch::Tensor forward(const torch::Tensor& x);
    /// "resnet18 FPN (tofmpi model)", "resnet18 FPN (tofmpi checkpoint, epoch 5)" or "TorchScript".
    std::string description() const;
    bool isTorchScript() const { return script_ != nullptr; }
    const ModelInfo& info() const { return info_; }

private:
    Fpn fpn_{nullptr};
    std::shared_ptr<torch::jit::Module> script_;
    ModelInfo info_;
    torch::Device device_{torch::kCPU};
};

} // namespace tofmpi
