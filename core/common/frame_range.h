#pragma once
/// @file frame_range.h
/// Frame selections as typed by users: "7", "3-9", "5-" (to the end), "-4", "all".

#include <string>

namespace tofmpi {

struct FrameRange {
    int first = 0, last = 0; ///< inclusive
    int count() const { return last - first + 1; }
};

/// Parses `text` against a recording of `frameCount` frames; throws Error(Usage) with a clear
/// message for malformed or out-of-range selections.
FrameRange parseFrameRange(const std::string& text, int frameCount);

} // namespace tofmpi
