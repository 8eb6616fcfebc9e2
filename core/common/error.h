#pragma once
/// @file error.h
/// Typed errors of the tofmpi core. Every failure that a user can cause (bad file, bad
/// parameter, unwritable output) is reported as a tofmpi::Error whose message names the file
/// and the problem; programs map the code to their exit status.

#include <stdexcept>
#include <string>

namespace tofmpi {

/// Error categories; the numbers are the documented exit codes of the `tofmpi` CLI.
enum class ErrorCode : int {
    Internal = 1,     ///< unexpected failure (a bug)
    Usage = 2,        ///< bad command line or parameter value
    InvalidInput = 3, ///< input missing, unreadable, truncated or inconsistent
    Output = 4,       ///< output cannot be written
};

class Error : public std::runtime_error {
public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const noexcept { return code_; }

private:
    ErrorCode code_;
};

/// A frame without a plausible floor (no upward plane with enough support, stages that
/// disagree, a plane above the camera or mostly wall): input error, exit code 3; batch runs
/// leave such a frame for review with the message instead of counting it as failed.
class NoFloorError : public Error {
public:
    explicit NoFloorError(const std::string& message) : Error(ErrorCode::InvalidInput, message) {}
};

/// Shorthands that build the message "<file>: <problem>".
[[noreturn]] void throwInputError(const std::string& file, const std::string& problem);
[[noreturn]] void throwUsageError(const std::string& problem);
[[noreturn]] void throwOutputError(const std::string& file, const std::string& problem);

} // namespace tofmpi
