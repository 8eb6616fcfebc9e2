#pragma once
/// @file presets.h
/// Named nominal camera presets. Values from ../shared/data/real/README.md (ADI sample
/// calibration, AD-96TOF1-EBZ EEPROM dump, the paper's Pico Zense intrinsics).

#include "geometry/camera.h"

#include <optional>
#include <string>
#include <vector>

namespace tofmpi {

struct CameraPreset {
    std::string name;        ///< e.g. "adsd3500-512"
    std::string description; ///< one line for --help and the GUI
    CameraModel camera;      ///< source = Preset, sourceDetail = name
};

/// All presets, in a stable order.
const std::vector<CameraPreset>& cameraPresets();
/// Preset by name (case-insensitive); throws Error(Usage) listing the valid names if unknown.
const CameraPreset& cameraPreset(const std::string& name);
/// The preset whose native size is width x height, if exactly one matches.
std::optional<CameraPreset> presetForSize(int width, int height);

} // namespace tofmpi
