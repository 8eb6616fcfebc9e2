#pragma once
/// @file fsf.h
/// FSF, the Frame Storage Format ADI's tof-viewer (v2.1-v4.1) and data_collect wrote: a 48-byte
/// file header ("FSF\0" at byte 4), one 36-byte StreamInfo per stream, an optional file header
/// and a comment, then per frame and stream {u32 timestamp, u32 size, optional stream header,
/// comment, data}, and a table of u64 frame offsets at FrameOffsetInfoLoc. There is no
/// calibration in it. Layout: ../shared/reference/adi-formats-current.md, section 2.

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace tofmpi {

constexpr std::uint32_t kFsfMagic = 0x00465346; ///< "FSF\0" on disk
constexpr std::size_t kFsfFileHeaderBytes = 48, kFsfStreamInfoBytes = 36, kFsfStreamHeaderBytes = 8;

/// StreamType values (fsf_definitions.h).
enum class FsfStreamType : std::uint32_t {
    Unknown = 0, Raw = 1, ActiveBr = 2, Phase = 3, X = 4, Y = 5, Depth = 6, Rgb = 7, RawNorm = 8,
    RawReal = 9, RawImag = 10, RawRealFilt = 11, RawImagFilt = 12, Radial = 13, RadialFilt = 14,
    CommonMode = 15, Conf = 16, Variance = 17, Reflectivity = 18,
};
/// ChannelFormat values: 1 u8, 2 s8, 3 u16, 4 s16, 5 u32, 6 s32, 7 u64, 8 s64, 9 float, 10 double.
enum class FsfChannel : std::uint32_t { U8 = 1, S8, U16, S16, U32, S32, U64, S64, F32, F64 };

/// "ACTIVE_BR", "RADIAL", ... ("type 42" for unknown values).
std::string fsfStreamTypeName(std::uint32_t type);
/// "u16", "s16", ... ("format 42" for unknown values).
std::string fsfChannelName(std::uint32_t channel);
/// Bytes per pixel of a channel format (0 for unknown values).
std::uint32_t fsfChannelBytes(std::uint32_t channel);

struct FsfStreamSpec {
    FsfStreamType type = FsfStreamType::Radial;
    FsfChannel channel = FsfChannel::U16;
    int rows = 0, cols = 0;
    std::string optionalHeader; ///< per frame (the viewer: "ADI" on the AB stream)
    std::string comment;        ///< per frame (the viewer: "IR", "DEPTH", "X", "Y", "Z")
};

struct FsfFileSpec {
    std::vector<FsfStreamSpec> streams;
    std::string optionalHeader = "ADI"; ///< as the viewer writes it
    std::string comment;
    std::uint16_t major = 1, minor = 1;
};

/// The `<name>_XYZ.fsf` streams of the ToF viewer, in the order it creates them: ACTIVE_BR u16
/// ("ADI", "IR"), RADIAL s16 ("DEPTH"), X, Y and DEPTH (Z) s16.
FsfFileSpec fsfViewerXyzSpec(int rows, int cols);

/// One frame: one image per stream (rows x cols, 1 channel of the stream's format) and the
/// frame's timestamp (the writers of ADI put the frame index there).
struct FsfFrame {
    std::vector<cv::Mat> planes;
    std::uint32_t timestamp = 0;
};

/// Writes an FSF file as fsf_common.cpp's SaveFile does (frames contiguous, the offset table
/// after the last one), atomically: test fixtures, fuzz seeds. Throws Error(Usage) for a plane
/// that does not match its stream, Error(Output) when it cannot write.
void writeFsf(const std::string& path, const FsfFileSpec& spec, const std::vector<FsfFrame>& frames);

} // namespace tofmpi
