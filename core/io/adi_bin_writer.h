#pragma once
/// @file adi_bin_writer.h
/// Writes ToF SDK v5-v6 `.bin` recordings (same layout as aditof::FrameHandler). The file is
/// written under a temporary name and renamed by finish(), so an interrupted run leaves no
/// half-written recording behind.

#include "io/adi_bin.h"

#include <opencv2/core/mat.hpp>

#include <cstdio>
#include <string>

namespace tofmpi {

class AdiBinWriter {
public:
    /// Throws Error(Output) if the temporary file cannot be created.
    explicit AdiBinWriter(const std::string& path);
    ~AdiBinWriter(); ///< without finish(): removes the temporary file
    AdiBinWriter(const AdiBinWriter&) = delete;
    AdiBinWriter& operator=(const AdiBinWriter&) = delete;

    /// Planes: depth CV_16UC1 (required unless empty), ab CV_16UC1, confidence CV_32FC1,
    /// xyz CV_16SC3; empty planes are left out and their metadata flags cleared. The metadata's
    /// width, height, bits and xyz flag are set from the planes.
    void writeFrame(AdiBinMetadata meta, const cv::Mat& depth, const cv::Mat& ab = {},
                    const cv::Mat& confidence = {}, const cv::Mat& xyz = {});
    /// Flushes and renames into place.
    void finish();
    int framesWritten() const { return frames_; }

private:
    void writeBytes(const void* data, std::size_t n);
    std::string path_, tmp_;
    std::FILE* file_ = nullptr;
    int frames_ = 0;
};

} // namespace tofmpi
