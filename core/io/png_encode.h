#pragma once
/// @file png_encode.h
/// 16-bit PNG encoding through libpng with fixed settings chosen for depth images: the Sub
/// filter and zlib level 1 (Huffman-only for one channel, "filtered" for three). OpenCV's
/// encoder lets libpng try every filter on every row; for 640x480 depth that is 2-3x slower
/// for files of the same size (one channel: ~8 vs ~16 ms, 295 KB; three: ~13 vs ~40 ms,
/// 437 KB on the 2-core CI machine), and PNG encoding is most of a batch job's time.

#include <QByteArray>

#include <opencv2/core/mat.hpp>

#include <string>

namespace tofmpi {

/// A CV_16UC1 or CV_16UC3 image (BGR, OpenCV's order: cv::imread gives it back) as PNG bytes;
/// throws Error(Output) naming `file` when the image has another type or encoding fails.
QByteArray encodePng16(const cv::Mat& image, const std::string& file);

} // namespace tofmpi
