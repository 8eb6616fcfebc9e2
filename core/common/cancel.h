#pragma once
/// @file cancel.h
/// Cooperative cancellation of long computations (the studio's live preview abandons runs
/// that a newer request made stale).

#include <exception>
#include <functional>

namespace tofmpi {

/// Polled by long computations; returning true abandons the run.
using CancelCheck = std::function<bool()>;

/// The exit status of a command that was cancelled (tofmpi train on SIGINT or SIGTERM).
constexpr int kExitCancelled = 6;

/// Thrown by a computation whose CancelCheck asked it to stop (not an error).
struct Cancelled : std::exception {
    const char* what() const noexcept override { return "cancelled"; }
};

} // namespace tofmpi
