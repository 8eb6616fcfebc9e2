#pragma once
/// @file adi_bin.h
/// ToF SDK v5-v6 `.bin` recordings (aditof::FrameHandler): frames concatenated without a file
/// header, each = 128-byte metadata, then depth (u16), AB (u16), confidence (f32) and XYZ
/// (3 x i16 mm, interleaved) planes, each present when its metadata flag says so.

#include "io/frame.h"
#include <cstdint>
#include <string>

namespace tofmpi {

/// The 36 defined bytes of aditof::Metadata (pack(1)); bytes 36-127 are undefined.
struct AdiBinMetadata {
    std::uint16_t width = 0, height = 0;
    std::uint8_t outputConfiguration = 0;
    std::uint8_t bitsInDepth = 0, bitsInAb = 0, bitsInConfidence = 0;
    std::uint16_t invalidPhaseValue = 0;
    std::uint8_t frequencyIndex = 0, abFrequencyIndex = 0;
    std::uint32_t frameNumber = 0;
    std::uint8_t imagerMode = 0, numberOfPhases = 0, numberOfFrequencies = 0, xyzEnabled = 0;
    std::uint32_t elapsedTimeFractional = 0, elapsedTimeSeconds = 0;
    std::int32_t sensorTemperature = 0, laserTemperature = 0;

    static constexpr std::size_t kSize = 128;
    /// Bytes of the whole frame, metadata included.
    std::uint64_t frameBytes() const;
    /// Empty if plausible, otherwise what is wrong.
    std::string problem() const;
    static AdiBinMetadata parse(const std::uint8_t* bytes);
    /// Frame number, timestamp (seconds + fraction / 2^32), temperatures and imager mode.
    void fillFrameMeta(FrameMeta& meta) const;
    void serialize(std::uint8_t* bytes) const; ///< writes kSize bytes (undefined ones zeroed)
};

} // namespace tofmpi
