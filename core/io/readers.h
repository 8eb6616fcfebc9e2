#pragma once
/// @file readers.h
/// Internal: the per-format readers behind openRecording() and their content probes.

#include "common/files.h"
#include "io/recording.h"

#include <memory>
#include <string>

namespace tofmpi::detail {

std::unique_ptr<Recording> openAdiBin(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openAditofDemo(const std::string& path, const OpenOptions& options,
                                          Format variant);
std::unique_ptr<Recording> openRawPlanes(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openPngFolder(const std::string& path, const OpenOptions& options);
std::unique_ptr<Recording> openPcd(const std::string& path, const OpenOptions& options);

/// Content probes, used by detectFormat().
bool probeAdiBin(const std::uint8_t* data, std::uint64_t size);
/// Returns the aditof-demo variant, or Format::Auto when the bytes are not one.
Format probeAditofDemo(const std::uint8_t* data, std::uint64_t size);
bool probePcd(const std::uint8_t* data, std::uint64_t size);
bool probePng(const std::uint8_t* data, std::uint64_t size);
/// A headerless plane of a well-known size (W*H*2 bytes per frame)? Fills width/height.
bool probeRawPlane(std::uint64_t size, int& width, int& height);

/// "<file>: frame <k> at byte offset <o>: <problem>"
std::string frameContext(const std::string& file, int frame, std::uint64_t offset);

} // namespace tofmpi::detail
