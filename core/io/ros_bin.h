#pragma once
/// @file ros_bin.h
/// The `.bin` "video" files of ADI's ROS packages (adi_3dtof_adtf31xx's read_rosbags writes them;
/// the floor detector, safety bubble and ADTF31xx drivers read them): a 36-byte header, the
/// first CameraInfo (K, D, R, P), then per frame `i64 t_ns | u16 depth | i64 t_ns | u16 AB`
/// (version 3 adds confidence, version 4 XYZ). Layout: ../shared/reference/adi-formats-current.md,
/// section 3.

#include <opencv2/core/mat.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tofmpi {

constexpr std::size_t kRosBinHeaderBytes = 36;

struct RosBinHeader {
    std::uint32_t totalFrames = 0, width = 0, height = 0, bytesPerPixel = 2, version = 2;
    std::uint32_t firstFramePosition = 0; ///< 280 + 8 nD
    std::uint32_t framePitch = 1048592;   ///< never updated by the writer; not used
    std::uint64_t deviceTimestampNs = 0;
    std::array<double, 9> K{};
    std::vector<double> D; ///< 8 (rational), 16 (v1: 8 zeros, then rational), 5 (plumb_bob) or 0
    std::array<double, 9> R{};
    std::array<double, 12> P{};

    /// Bytes of one frame record for this version and size.
    std::uint64_t frameBytes() const;
};

struct RosBinFrame {
    cv::Mat depth, ab, confidence, xyz; ///< CV_16UC1 (confidence too), xyz CV_16SC3 (version 4)
    std::int64_t stampNs = 0;
};

/// The header and camera-info bytes (the first-frame position and bytes per pixel set).
std::vector<std::uint8_t> rosBinHeaderBytes(RosBinHeader header);

/// Writes a ROS `.bin` as read_rosbags does (test fixtures, fuzz seeds, benchmarks): the header's
/// size, version, K/D/R/P and first-frame position from `header`, the frame count from `frames`;
/// atomically. Throws Error(Usage) for planes of another size, Error(Output) when it cannot write.
void writeRosBin(const std::string& path, RosBinHeader header, const std::vector<RosBinFrame>& frames);

} // namespace tofmpi
