#pragma once
/// @file depth_stats.h
/// Summary statistics of a depth image (valid pixels only: > 0 and finite).

#include <opencv2/core/mat.hpp>

#include <cstddef>

namespace tofmpi {

struct DepthStats {
    std::size_t pixels = 0, valid = 0;
    double minMm = 0, maxMm = 0, meanMm = 0, medianMm = 0, stdMm = 0;
    double validFraction() const { return pixels ? double(valid) / pixels : 0.0; }
};

DepthStats depthStats(const cv::Mat& depthMm);

} // namespace tofmpi
