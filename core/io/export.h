#pragma once
/// @file export.h
/// Export of recording frames to files: the one function behind `tofmpi export` and the
/// studio's export action.

#include "common/frame_range.h"
#include "io/recording.h"

#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

enum class ExportFormat {
    Png16, ///< frame_NNNNN.png: depth, uint16 mm (rounded, saturated)
    Pcd,   ///< frame_NNNNN.pcd: organized binary PCD, metres, NaN invalid
    Ply,   ///< frame_NNNNN.ply: binary PLY of the valid points, metres
    Npy,   ///< frame_NNNNN_depth.npy (float32 mm, H x W) and frame_NNNNN_xyz.npy (float32 m, H x W x 3)
};
ExportFormat parseExportFormat(const std::string& name);
std::string exportFormatName(ExportFormat f);

struct ExportParams {
    FrameRange frames;
    std::string outDir;
    ExportFormat format = ExportFormat::Png16;
};

struct ExportResult {
    int framesWritten = 0;
    std::vector<std::string> files; ///< in order of writing (camera.json last)
};

/// Writes the frames of the range into outDir (created if needed), plus `camera.json` with the
/// recording's camera so that an exported PNG folder re-opens with the same intrinsics.
/// `progress(done, total)` is called after each frame. Throws Error on bad input or output.
ExportResult exportFrames(const Recording& recording, const ExportParams& params,
                          const std::function<void(int, int)>& progress = {});

} // namespace tofmpi
