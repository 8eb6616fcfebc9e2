#pragma once
/// @file readers.h
/// Internal: the per-format readers behind openRecording() and their content probes.

#include "common/files.h"
#include "io/recording.h"

#include <memory>
#include <string>

namespace tofmpi {
class MessageSource;
}

namespace tofmpi::detail {

/// The topic container behind a recording of ROS topics (nullptr for other formats).
std::shared_ptr<const MessageSource> openMessageSource(const std::string& path, Format format);
std::shared_ptr<const MessageSource> openRos1BagSource(const std::string& path);
std::unique_ptr<Recording> openRos1Bag(const std::string& path, const OpenOptions& options);
/// The ROS 1 bag magic "#ROSBAG V2.0\n"?
bool probeRos1Bag(const std::uint8_t* data, std::uint64_t size);

std::unique_ptr<Recording> openAdiBin(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openAditofDemo(const std::string& path, const OpenOptions& options,
                                          Format variant);
std::unique_ptr<Recording> openRawPlanes(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openPngFolder(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openPcd(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openAdcam(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openRosBin(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openInterleaved(const std::string& path, const OpenOptions& options);

/// Content probes, used by detectFormat().
bool probeAdiBin(const std::uint8_t* data, std::uint64_t size);
/// Returns the aditof-demo variant, or Format::Auto when the bytes are not one.
Format probeAditofDemo(const std::uint8_t* data, std::uint64_t size);
bool probePcd(const std::uint8_t* data, std::uint64_t size);
bool probePng(const std::uint8_t* data, std::uint64_t size);
/// The record tag and formatVersion 1: 100 with a known header size, 60 with another, else 0.
int probeAdcam(const std::uint8_t* data, std::uint64_t size);
/// A consistent ROS .bin header (version 1-4, the camera info where the first frame begins)?
bool probeRosBin(const std::uint8_t* data, std::uint64_t size);
/// A whole number of 5-byte interleaved frames of a known sensor size?
bool probeInterleaved(const std::uint8_t* data, std::uint64_t size);
/// A headerless plane of a well-known size (W*H*2 bytes per frame)? Fills width/height.
bool probeRawPlane(std::uint64_t size, int& width, int& height);

/// "<file>: frame <k> at byte offset <o>: <problem>"
std::string frameContext(const std::string& file, int frame, std::uint64_t offset);

} // namespace tofmpi::detail
