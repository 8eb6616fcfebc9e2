#pragma once
/// @file ros_messages.h
/// Decoders of the three messages a ToF recording of ROS carries: sensor_msgs/Image,
/// sensor_msgs/CameraInfo and sensor_msgs/PointCloud2, from ROS 1 serialization (bags) or CDR
/// (ROS 2: rosbag2 .db3 and MCAP). The decoded views point into the message bytes. Every decoder
/// checks each length against the bytes there are and throws Error(InvalidInput) naming
/// `context` (file, topic, message) and the offset of the problem.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tofmpi {

enum class RosEncoding {
    Ros1, ///< ROS 1 serialization: little-endian, packed, strings without NUL
    Cdr,  ///< ROS 2 CDR with its 4-byte encapsulation header (little- or big-endian)
};

struct RosHeader {
    std::int64_t stampNs = 0;
    std::string frameId;
};

struct RosImage {
    RosHeader header;
    std::uint32_t height = 0, width = 0, step = 0;
    std::string encoding;
    bool bigEndian = false;
    const std::uint8_t* data = nullptr;
    std::size_t dataBytes = 0;
};

struct RosCameraInfo {
    RosHeader header;
    std::uint32_t height = 0, width = 0;
    std::string distortionModel;
    std::vector<double> D;
    std::array<double, 9> K{}, R{};
    std::array<double, 12> P{};
};

struct RosPointField {
    std::string name;
    std::uint32_t offset = 0, count = 1;
    std::uint8_t datatype = 0; ///< 7 = FLOAT32
};

struct RosPointCloud2 {
    RosHeader header;
    std::uint32_t height = 0, width = 0, pointStep = 0, rowStep = 0;
    std::vector<RosPointField> fields;
    bool bigEndian = false, isDense = false;
    const std::uint8_t* data = nullptr;
    std::size_t dataBytes = 0;
};

RosImage decodeRosImage(const std::uint8_t* bytes, std::size_t size, RosEncoding enc, const std::string& context);
RosCameraInfo decodeRosCameraInfo(const std::uint8_t* bytes, std::size_t size, RosEncoding enc,
                                  const std::string& context);
RosPointCloud2 decodeRosPointCloud2(const std::uint8_t* bytes, std::size_t size, RosEncoding enc,
                                    const std::string& context);

/// Encoders of the same messages (test fixtures, fuzz seeds, benchmarks).
std::vector<std::uint8_t> encodeRosImage(const RosImage& m, RosEncoding enc);
std::vector<std::uint8_t> encodeRosCameraInfo(const RosCameraInfo& m, RosEncoding enc);
std::vector<std::uint8_t> encodeRosPointCloud2(const RosPointCloud2& m, RosEncoding enc);

} // namespace tofmpi
