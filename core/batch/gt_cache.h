#pragma once
/// @file gt_cache.h
/// Ground truth kept beside a review project by `tofmpi batch-gt`, so that `tofmpi
/// export-dataset` does not compute it a second time: `<project>.gt/NNNNN-<key>.png` (16-bit
/// mm), where the key hashes everything the result depends on (the recording's content hash,
/// the frame, the parameters and the tool version). A frame whose parameters changed in a
/// later review has another key, so a stale file is never used.

#include "groundtruth/params.h"

#include <QByteArray>

#include <opencv2/core/mat.hpp>

#include <string>

namespace tofmpi {

/// "<project without .tofmpi.json>.gt".
std::string gtCacheFolder(const std::string& projectPath);
std::string gtCacheFile(const std::string& projectPath, const std::string& recordingHash, int frame,
                        const GroundTruthParams& params);

/// The cached PNG's bytes (and, when `depth` is given, its decoded image) when the file exists
/// and is a whole 16-bit one-channel PNG of width x height; false otherwise (then the ground
/// truth is computed). Without `depth` only the header and the end chunk are checked (decoding
/// costs more than a third of an export's time).
bool readGtCache(const std::string& file, int width, int height, QByteArray& png, cv::Mat* depth = nullptr);

} // namespace tofmpi
