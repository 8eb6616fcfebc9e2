#pragma once
/// @file ros2_db3_writer.h
/// Writes rosbag2 sqlite3 storage files (`.db3`) with the tables rosbag2 makes, from already
/// serialized messages (test fixtures, fuzz seeds, benchmarks).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tofmpi::test {

struct Ros2Message {
    std::string topic;
    std::int64_t timeNs = 0;
    std::vector<std::uint8_t> data;
};

/// "sensor_msgs/msg/CameraInfo" for topics with camera_info in their name, else
/// "sensor_msgs/msg/Image".
std::string imageOrCameraInfoType(const std::string& topic);

/// Writes `messages` to a new `path` in one transaction (topic ids in order of first use, types
/// from `typeOf`), each compressed with zstd when `zstd` (compression_mode MESSAGE).
/// `serialization` is the topics' serialization_format. Throws tofmpi::Error(Output) when
/// SQLite fails.
void writeRos2Db3(const std::string& path, const std::vector<Ros2Message>& messages, bool zstd = false,
                  const std::string& serialization = "cdr",
                  const std::function<std::string(const std::string&)>& typeOf = imageOrCameraInfoType);

} // namespace tofmpi::test
