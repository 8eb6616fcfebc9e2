#pragma once
/// @file ros1_bag_writer.h
/// Writes ROS 1 bags of already serialized messages through librosbag-storage (test fixtures,
/// fuzz seeds, benchmarks): sensor_msgs/Image, CameraInfo and PointCloud2 bytes made by
/// encodeRos*() of io/ros_messages.h, with the md5 sums ROS gives those types.

#include "io/ros_messages.h"

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tofmpi::test {

enum class BagCompression { None, Bz2, Lz4 };

/// A sensor_msgs/Image of `m` (its rows packed, little-endian) in `enc`, frame id "tof".
std::vector<std::uint8_t> imageMessage(const cv::Mat& m, const std::string& encoding, std::int64_t stampNs,
                                       RosEncoding enc = RosEncoding::Ros1);

class Ros1BagWriter {
public:
    Ros1BagWriter(const std::string& path, BagCompression compression = BagCompression::None);
    ~Ros1BagWriter();
    /// `type` is "sensor_msgs/Image", "sensor_msgs/CameraInfo" or "sensor_msgs/PointCloud2".
    void write(const std::string& topic, const std::string& type, std::int64_t timeNs,
               const std::vector<std::uint8_t>& bytes);
    void close();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace tofmpi::test
