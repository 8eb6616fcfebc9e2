#pragma once
/// @file model_file.h
/// tofmpi model files: the FPN's weights (torch::serialize archive) with their metadata
/// (architecture, backbone, normalization, training summary, tool version) as JSON inside
/// the archive. Written atomically; loading checks the metadata and reports, naming the file,
/// anything that does not match (not a model, another architecture, a newer version, weights
/// of another shape).

#include "model/fpn.h"

#include <QJsonObject>

#include <string>

namespace tofmpi {

struct ModelInfo {
    static constexpr int kFormatVersion = 1;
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
/// Reads a model file; throws Error(InvalidInput) naming the file and the problem.
LoadedModel loadModel(const std::string& path);

} // namespace tofmpi
