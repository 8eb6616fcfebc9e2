#pragma once
/// @file frame.h
/// One frame of a recording with every plane the source provides.

#include "geometry/camera.h"
#include "geometry/cloud.h"

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tofmpi {

/// Per-frame metadata (whatever the format stores; absent fields stay at their defaults).
struct FrameMeta {
    std::uint32_t frameNumber = 0;
    double timestampS = 0;      ///< seconds (ToF SDK: seconds + fraction / 2^32)
    bool hasTemperatures = false;
    int sensorTemperatureC = 0;
    int laserTemperatureC = 0;
    int imagerMode = -1;
    std::uint64_t byteOffset = 0; ///< where the frame starts in its file
    std::string sourceFile;       ///< file the frame came from (PNG folders: the image)
};

struct Frame {
    int index = -1;
    cv::Mat depth;      ///< CV_32FC1, millimetres, 0 = invalid (always present)
    cv::Mat ab;         ///< CV_16UC1 active brightness / IR, or empty
    cv::Mat confidence; ///< CV_32FC1, or empty
    cv::Mat xyz;        ///< CV_16SC3 mm (ADI XYZ plane), or empty
    cv::Mat points;     ///< CV_32FC3 metres, organized, NaN invalid (PCD sources), or empty
    CameraModel camera; ///< intrinsics, their source and the depth kind of this frame
    FrameMeta meta;

    int width() const { return depth.cols; }
    int height() const { return depth.rows; }
};

/// "FILE: frame N" (or "frame N" without a source file), for messages about a frame.
std::string frameContext(const Frame& frame);

/// The frame's organized point cloud in metres: its own points (PCD sources), otherwise its
/// depth back-projected with its camera.
PointCloud frameCloud(const Frame& frame);

} // namespace tofmpi
