#pragma once
/// @file describe.h
/// A recording described as JSON: what `tofmpi info --json` prints and the studio's
/// "Recording info" shows. Keys: path, bytes, format, format_detail, frames, width, height,
/// planes, depth_kind, intrinsics {fx, fy, cx, cy, source, source_detail, distortion,
/// undistort}, header {...}, warnings [...], first_frame {valid_fraction, min_mm, max_mm,
/// mean_mm, median_mm, std_mm, frame_number, timestamp_s}.

#include "io/recording.h"

#include <QJsonObject>

namespace tofmpi {

QJsonObject describeRecording(const Recording& recording);

} // namespace tofmpi
