#pragma once
/// @file export_dataset.h
/// `tofmpi export-dataset`: the accepted frames of review projects in the reference code's
/// dataset layout, for training (paper-code.md 3; `tofmpi train --dataset` reads it back):
///   DIR/combined_ddd/{train,test}/NNNNN.png  3-channel 16-bit depth (mm in every channel)
///   DIR/depth_gt/{train,test}/NNNNN.png      1-channel 16-bit ground truth (mm)
///   DIR/ab/{train,test}/NNNNN.png            1-channel 16-bit active brightness, for frames
///                                            that have it (the input of depth+ab models)
///   DIR/camera.json                          the camera (the loss needs the intrinsics)
///   DIR/manifest.json, DIR/manifest.csv      per frame: source recording and frame, project,
///                                            parameters, seed, result summary, tool version
/// and optionally DIR/clouds/{train,test}/NNNNN_{raw,gt}.pcd|ply and
/// DIR/npy/{train,test}/NNNNN_{raw,gt}.npy (float32 mm).
///
/// NNNNN numbers the accepted frames of all projects in order (projects as given, frames
/// ascending); the split is a seeded shuffle of that list, so shards agree on it.

#include "batch/batch_run.h"
#include "io/recording.h"

#include <functional>
#include <string>
#include <vector>

namespace tofmpi {

enum class DatasetClouds { None, Pcd, Ply };

struct ExportDatasetParams {
    std::vector<std::string> projects; ///< review project files (FILE.tofmpi.json)
    std::string outDir;
    int splitTrain = 2, splitTest = 1;  ///< --split 2:1 (the reference's)
    std::uint64_t seed = 1;             ///< of the split's shuffle
    DatasetClouds clouds = DatasetClouds::None;
    bool npy = false;
    Shard shard;
    int jobs = 1;
    bool resume = false;
    OpenOptions open;                   ///< how the recordings are opened
    /// Throws Error(Usage) naming the bad value.
    void validate() const;
};

/// "2:1" -> 2, 1; throws Error(Usage).
void parseSplit(const std::string& text, int& train, int& test);
DatasetClouds parseDatasetClouds(const std::string& text);

/// Runs the export (or resumes it). Throws Error for problems with the run as a whole (a
/// project that does not load, recordings with different cameras, an unwritable folder); a
/// frame that fails is reported through `failed`, left out and counted in the summary. When
/// `cancel` returns true no further frame starts and Cancelled is thrown: no manifest is
/// written, and the journal lets `resume` finish the run.
BatchSummary exportDataset(const ExportDatasetParams& params,
                           const std::function<void(const BatchProgress&)>& progress = {},
                           const std::function<void(const BatchFailure&)>& failed = {},
                           const std::function<bool()>& cancel = {});

} // namespace tofmpi
