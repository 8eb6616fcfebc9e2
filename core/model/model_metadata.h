#pragma once
/// @file model_metadata.h
/// The metadata inside tofmpi model files and training checkpoints (JSON text stored in the
/// torch archive), parsed and checked without libtorch: model_file.cpp uses it, and the fuzz
/// target tests/fuzz/fuzz_model_metadata feeds it arbitrary bytes. Part of tofmpi_core.

#include <QJsonObject>

#include <string>

namespace tofmpi {

/// What a model sees. `Depth`: the depth in all three channels (the paper's). `DepthAb`: depth,
/// depth and the frame's active brightness as an albedo proxy (inference.h). Stored in model
/// files and checkpoints ("input"; absent = depth) and checked when a frame is corrected.
enum class ModelInput { Depth, DepthAb };
std::string modelInputName(ModelInput input); ///< "depth" or "depth+ab"
/// "depth" or "depth+ab"; throws Error(Usage) naming the value otherwise.
ModelInput parseModelInput(const std::string& text);

/// The residual head's bound of files written before it was stored, and the largest accepted
/// (FpnConfig uses the same values; this header does without libtorch).
constexpr double kLegacyResidualScale = 0.02;
constexpr double kMaxResidualScale = 0.5;

/// How the residual head brings its quarter-resolution correction to the frame's resolution
/// (fpn.h): bilinear (files without "upsampling"), or depth-guided.
enum class Upsampling { Bilinear, DepthGuided };
std::string upsamplingName(Upsampling u); ///< "bilinear" or "depth-guided"
/// "bilinear" or "depth-guided"; throws Error(Usage) naming the value otherwise.
Upsampling parseUpsampling(const std::string& text);

struct ModelMetadata {
    bool checkpoint = false;   ///< a training checkpoint's ("tofmpi-checkpoint") metadata
    int version = 1;           ///< model format version (model files)
    int backbone = 18;         ///< 18, 34, 50 or 101
    std::string head = "reference"; ///< output head: reference or residual (absent = reference)
    std::string normalization = "input-max";
    ModelInput input = ModelInput::Depth;
    /// The residual head's bound ("residual_scale"; absent = kLegacyResidualScale).
    double residualScale = kLegacyResidualScale;
    Upsampling upsampling = Upsampling::Bilinear; ///< "upsampling" (residual head; absent = bilinear)
    QJsonObject training;      ///< model files: free form; checkpoints: dataset and epoch
    std::string toolVersion;
    int epochsDone = 0;        ///< checkpoints
};

/// A model file's metadata; `maxVersion` is the newest format this tofmpi reads. Throws
/// Error(InvalidInput) naming `path` and the problem (not JSON, another format, a newer version,
/// another architecture, an unsupported backbone or normalization, a residual scale outside (0, 0.5],
/// an unknown upsampling).
ModelMetadata parseModelMetadata(const std::string& text, const std::string& path, int maxVersion);
/// A training checkpoint's metadata; throws Error(InvalidInput) naming `path`.
ModelMetadata parseCheckpointMetadata(const std::string& text, const std::string& path);

} // namespace tofmpi
