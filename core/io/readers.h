#pragma once
/// @file readers.h
/// Internal: the per-format readers behind openRecording() and their content probes.

#include "common/files.h"
#include "io/recording.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace tofmpi {
class MessageSource;
}

namespace tofmpi::detail {

/// The topic container behind a recording of ROS topics (nullptr for other formats).
std::shared_ptr<const MessageSource> openMessageSource(const std::string& path, Format format);
std::shared_ptr<const MessageSource> openRos1BagSource(const std::string& path);
std::unique_ptr<Recording> openRos1Bag(const std::string& path, const OpenOptions& options);
std::shared_ptr<const MessageSource> openRos2BagSource(const std::string& path);
std::unique_ptr<Recording> openRos2Bag(const std::string& path, const OpenOptions& options);
std::shared_ptr<const MessageSource> openMcapSource(const std::string& path);
std::shared_ptr<const MessageSource> openMcapFolderSource(const std::string& folder, const std::vector<std::string>& files,
                                                          const std::string& yaml, const std::string& storage);
std::unique_ptr<Recording> openMcap(const std::string& path, const OpenOptions& options);
/// SQLite's magic (a rosbag2 .db3)?
bool probeDb3(const std::uint8_t* data, std::uint64_t size);
/// A folder with a metadata.yaml (a rosbag2 bag)?
bool isRos2BagFolder(const std::string& path);
/// The MCAP magic?
bool probeMcap(const std::uint8_t* data, std::uint64_t size);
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
std::unique_ptr<Recording> openFsf(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openInterleaved(const std::string& path, const OpenOptions& options);

/// Content probes, used by detectFormat().
bool probeAdiBin(const std::uint8_t* data, std::uint64_t size);
/// Returns the aditof-demo variant, or Format::Auto when the bytes are not one.
Format probeAditofDemo(const std::uint8_t* data, std::uint64_t size);
/// The ToF viewer's `.raw` (12-byte header {height, width, requested frames}, AB then depth):
/// all requested frames, or fewer of a known sensor size.
bool probeViewerRaw(const std::uint8_t* data, std::uint64_t size);
/// The "FSF\0" magic at byte 4?
bool probeFsf(const std::uint8_t* data, std::uint64_t size);
bool probePcd(const std::uint8_t* data, std::uint64_t size);
bool probePng(const std::uint8_t* data, std::uint64_t size);
/// The record tag and formatVersion 1: 100 with a known header size, 60 with another, else 0.
int probeAdcam(const std::uint8_t* data, std::uint64_t size);
/// A consistent ROS .bin header (version 1-4, the camera info where the first frame begins)?
bool probeRosBin(const std::uint8_t* data, std::uint64_t size);
/// A whole number of 5-byte interleaved frames of a known sensor size?
bool probeInterleaved(const std::uint8_t* data, std::uint64_t size);
/// The sensor sizes (width, height) headerless files are matched against.
const std::vector<std::pair<int, int>>& knownSensorSizes();
/// A headerless plane of a well-known size (W*H*2 bytes per frame)? Fills width/height.
bool probeRawPlane(std::uint64_t size, int& width, int& height);

/// How smooth a frame's u16 depth (the first 2 of every `bpp` bytes) is down its columns when
/// read `w` wide: the mean |step| over the mean depth on a sample (1e9 without enough pixels).
/// The true width gives the smoothest image: headerless sizes and unflagged rotations are told
/// by it.
double depthColumnRoughness(const std::uint8_t* data, int w, int h, int bpp);

/// "<file>: frame <k> at byte offset <o>: <problem>"
std::string frameContext(const std::string& file, int frame, std::uint64_t offset);

} // namespace tofmpi::detail
