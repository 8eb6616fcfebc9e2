#pragma once
/// @file adcam.h
/// ADI's `.adcam` stream recordings (libaditof, the ADCAM kit, the ToF viewer): a flat sequence
/// of records `u32 FFFFFFFF | u32 size | payload`, the first one the recording header
/// (`offlineparameter_struct`), each further one a frame: depth u16 | AB u16 | confidence, as the
/// header lists them. The header comes in variants that all say formatVersion 1 and are told
/// apart by their size: 664 bytes (H0/H1), 668 (H2: rotationEnabled) and 832 (H3: also the RGBD
/// calibration block). Layout: ../shared/reference/adi-formats-current.md, section 1.

#include "geometry/camera.h"
#include "io/adi_bin.h"

#include <opencv2/core/mat.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace tofmpi {

constexpr std::uint32_t kAdcamTag = 0xffffffffu;
constexpr std::uint32_t kAdcamHeaderH1 = 664, kAdcamHeaderH2 = 668, kAdcamHeaderH3 = 832;

/// `TofiXYZDealiasData`: the ISP's dealias parameters and the mode's intrinsics.
struct AdcamDealias {
    std::int32_t nRows = 0, nCols = 0;
    std::uint8_t nFreqs = 0, rowBinFactor = 1, colBinFactor = 1;
    std::uint16_t nOffsetRows = 0, nOffsetCols = 0, nSensorRows = 0, nSensorCols = 0;
    std::array<std::uint8_t, 3> freqIndex{};
    std::array<std::uint16_t, 3> freq{};
    /// fx fy cx cy codx cody k1 k2 k3 k4 k5 k6 p2 p1 (the file's order)
    std::array<float, 14> intrinsics{};
};

/// One `fDataDetails` entry.
struct AdcamDataDetail {
    std::string type;
    std::uint32_t width = 0, height = 0, subelementSize = 0, subelementsPerElement = 0, bytesCount = 0;
};

/// The header record's fields (all variants).
struct AdcamHeader {
    std::uint32_t size = kAdcamHeaderH2; ///< 664, 668 or 832: the variant
    std::uint32_t numberOfFrames = 0;    ///< patched when recording stops; 0 if it never did
    std::uint32_t formatVersion = 1;
    std::uint16_t frameRate = 0;
    std::uint16_t metadataInAb = 0; ///< the first 128 bytes of the AB plane hold the frame header
    std::uint32_t rotationEnabled = 0; ///< H2/H3: frames (and the stored size) rotated 90 deg clockwise
    AdcamDealias dealias;
    std::uint32_t mode = 0, width = 0, height = 0, totalCaptures = 0;
    std::uint8_t modeNumber = 0;
    std::vector<std::string> frameContent; ///< "depth", "ab", "conf", "xyz", "metadata", "rgb"
    std::uint8_t numberOfFrequencies = 0, numberOfPhases = 0;
    std::int32_t pixelFormatIndex = 0, frameWidthInBytes = 0, frameHeightInBytes = 0;
    std::int32_t baseResolutionWidth = 0, baseResolutionHeight = 0, metadataSize = 128, isPcm = 0;
    std::vector<AdcamDataDetail> dataDetails;
    std::uint32_t rgbdCalibrationValid = 0;       ///< H3
    std::array<float, 40> rgbdCalibration{};      ///< H3: ToF K(14), RGB K(14), R(9), t(3)

    bool has(const std::string& plane) const;
    bool hasRotationField() const { return size >= kAdcamHeaderH2; }
};

/// Parses a header payload of `size` bytes (664, 668 or 832); throws Error(InvalidInput) naming
/// `file` and the problem for another size or an inconsistent header.
AdcamHeader parseAdcamHeader(const std::uint8_t* payload, std::uint32_t size, const std::string& file);
/// The payload bytes of a header (its `size`).
std::vector<std::uint8_t> serializeAdcamHeader(const AdcamHeader& h);

/// The pinhole-plus-rational camera of a header at the stored frame size: the mode's intrinsics
/// with binning and crop applied (and turned with the frames when they are rotated).
CameraModel adcamCamera(const AdcamHeader& h, int storedWidth, int storedHeight, bool rotated);

/// The ADSD3500 frame header the SDK keeps in the first 128 bytes of the AB plane when the header
/// says so (the same 36-byte aditof::Metadata as the ToF SDK .bin's: AdiBinMetadata).
constexpr std::size_t kAdcamAbMetadataBytes = 128;

/// Writes `.adcam` recordings (test fixtures, fuzz seeds, benchmarks) as libaditof does: the
/// header record first, a record per frame, the frame count patched at byte 8 by finish(). The
/// file is written under a temporary name and renamed by finish() (or by abandon(), which leaves
/// the recording as one that was never stopped: frame count 0).
class AdcamWriter {
public:
    /// The header's width and height are the stored frame size (swapped already when rotated).
    AdcamWriter(const std::string& path, const AdcamHeader& header);
    ~AdcamWriter();
    AdcamWriter(const AdcamWriter&) = delete;
    AdcamWriter& operator=(const AdcamWriter&) = delete;

    /// depth CV_16UC1 (the stored size), ab CV_16UC1, confidence CV_32FC1, as the header lists
    /// them; with metadataInAb the metadata goes into the AB plane's first 128 bytes.
    /// `recordBytes` > 0 writes a record of that size instead (older SDKs: half the buffer).
    void writeFrame(const cv::Mat& depth, const cv::Mat& ab = {}, const cv::Mat& confidence = {},
                    const AdiBinMetadata& meta = {}, std::size_t recordBytes = 0);
    /// Raw bytes as they come (damaged records for tests).
    void writeRecord(std::uint32_t tag, std::uint32_t size, const void* payload, std::size_t payloadBytes);
    void finish();  ///< patches the frame count, renames into place
    void abandon(); ///< renames into place without the frame count (a recording never stopped)

private:
    void put(const void* data, std::size_t n);
    void close(bool patchCount);
    std::string path_, tmp_;
    std::FILE* file_ = nullptr;
    AdcamHeader header_;
    std::uint32_t frames_ = 0;
};

} // namespace tofmpi
