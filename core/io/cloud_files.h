#pragma once
/// @file cloud_files.h
/// Writers for exported frames: binary little-endian PLY (valid points only), NumPy .npy
/// arrays, 16-bit PNG depth. Every writer writes atomically and throws Error(Output) naming
/// the file on failure.

#include "geometry/cloud.h"

#include "io/png_encode.h"

#include <opencv2/core/mat.hpp>

#include <string>

namespace tofmpi {

/// PLY with float x y z of the valid points (metres).
void writePly(const std::string& file, const PointCloud& cloud);
/// A .npy (format 1.0) of a continuous single- or multi-channel Mat: shape (rows, cols) or
/// (rows, cols, channels); uint16, int16 and float32 element types.
void writeNpy(const std::string& file, const cv::Mat& array);
/// Depth (CV_32FC1 mm) rounded to the nearest mm and saturated to uint16, as a 16-bit PNG.
void writeDepthPng(const std::string& file, const cv::Mat& depthMm);
/// Depth in mm rounded and saturated to CV_16UC1 (0 stays 0).
cv::Mat depthToU16(const cv::Mat& depthMm);

} // namespace tofmpi
