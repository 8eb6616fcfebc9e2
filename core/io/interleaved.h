#pragma once
/// @file interleaved.h
/// ADSD3500 interleaved dumps: the ISP's "depth, confidence and AB interleaved" output saved as
/// raw frames (ADI's tools/Visualize/interleaved_data), no header, no metadata. Each pixel packs
/// depth, confidence and AB in 3 to 5 bytes (the packings of the SDK's DeInterleaveDepth); the
/// frame size and count come from the file size. In ADI's public sample dumps the AB plane is
/// displaced by 32 pixels along each row; the reader undoes it by default for those dumps
/// (5 bytes a pixel, 512 x 512), see OpenOptions::abShiftPx.

#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace tofmpi {

/// Bits of depth, confidence and AB per pixel.
struct InterleavedPacking {
    int depthBits = 16, confidenceBits = 8, abBits = 16;
    int bytesPerPixel() const { return (depthBits + confidenceBits + abBits) / 8; }
    std::string name() const; ///< "16-8-16"
    bool operator==(const InterleavedPacking& o) const
    {
        return depthBits == o.depthBits && confidenceBits == o.confidenceBits && abBits == o.abBits;
    }
};

/// The packings the SDK defines: 16-8-16 (5 bytes, the ISP default), 16-0-16, 16-8-8, 12-4-16
/// (4 bytes), 12-4-8 and 16-8-0 (3 bytes).
const std::vector<InterleavedPacking>& interleavedPackings();
/// Parses "16-8-16" (also "16/8/16"); throws Error(Usage) naming the known ones.
InterleavedPacking parseInterleavedPacking(const std::string& name);
/// All packing names, comma separated.
std::string interleavedPackingNames();

/// The AB displacement seen in ADI's public sample dumps (pixels along a row).
constexpr int kSampleDumpAbShiftPx = 32;
/// Whether the sample dumps' AB displacement is undone by default for a dump of this packing
/// and frame size (the public samples: 16-8-16, 512 x 512).
bool abShiftOnByDefault(const InterleavedPacking& packing, int width, int height);

/// One frame to write: depth (CV_16UC1 or CV_32FC1, mm), confidence (CV_8UC1 or CV_32FC1) and AB
/// (CV_16UC1); a plane the packing has no bits for is ignored, a missing one is written as 0.
struct InterleavedFrame {
    cv::Mat depth, confidence, ab;
};

/// Writes an interleaved dump (test fixtures, fuzz seeds, benchmarks), its AB plane displaced by
/// abShiftPx as in the sample dumps (so that a reader undoing abShiftPx gets `ab` back). Written
/// atomically; throws Error(Output) when it cannot be, Error(Usage) for planes of another size.
void writeInterleavedDump(const std::string& path, const std::vector<InterleavedFrame>& frames,
                          const InterleavedPacking& packing = {}, int abShiftPx = 0);

} // namespace tofmpi
