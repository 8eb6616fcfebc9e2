#pragma once
/// @file memory.h
/// Process-wide memory settings for programs that process frames over and over.

namespace tofmpi {

/// Keeps freed buffers in the heap instead of returning them to the system (glibc malloc):
/// per-frame buffers of megabytes are then reused without a page fault per 4 KiB, which costs
/// more than the computation on a virtual machine. Call once at program start.
void keepFreedFrameBuffers();

} // namespace tofmpi
