#pragma once
/// @file sidecar.h
/// The camera JSON sidecar: `<recording>.camera.json` next to a recording file (or
/// `camera.json` inside a folder recording). Keys:
///   { "width": 640, "height": 480, "fx": .., "fy": .., "cx": .., "cy": ..,
///     "depth_kind": "z" | "radial",
///     "distortion": { "model": "none" | "brown" | "rational",
///                     "k1": .., "k2": .., "p1": .., "p2": .., "k3": .., "k4": .., "k5": .., "k6": .. },
///     "undistort": true }
/// width/height, depth_kind, distortion and undistort are optional.

#include "geometry/camera.h"

#include <QJsonObject>

#include <optional>
#include <string>

namespace tofmpi {

/// Where the sidecar of a recording path lives.
std::string cameraSidecarPath(const std::string& recordingPath);

/// Reads the sidecar of a recording if it exists (nullopt if there is none). A sidecar that
/// exists but is malformed throws Error(InvalidInput) naming the sidecar and the key.
/// `hasDepthKind` (optional) tells whether the file states the depth kind.
std::optional<CameraModel> readCameraSidecar(const std::string& recordingPath,
                                             bool* hasDepthKind = nullptr);

/// Parses a camera JSON file (same keys); `file` names it in errors.
CameraModel readCameraJson(const std::string& file, bool* hasDepthKind = nullptr);

/// Writes the camera as JSON to `file` atomically; throws Error(Output) on failure.
void writeCameraJson(const std::string& file, const CameraModel& camera);

QJsonObject cameraToJson(const CameraModel& camera);
/// `context` names the file in errors.
CameraModel cameraFromJson(const QJsonObject& obj, const std::string& context);

} // namespace tofmpi
