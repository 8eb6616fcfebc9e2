#pragma once
/// @file fuzz_support.h
/// Helpers of the libFuzzer targets: the input written to a scratch file (the readers take
/// paths and memory-map them), and the rule every target checks: bad input may only end in a
/// tofmpi::Error. Anything else (a crash, a sanitizer report, another exception) is a finding.

#include "common/error.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <unistd.h>

namespace tofmpi::fuzz {

/// Writes the input to $TMPDIR/tofmpi-fuzz-<pid><suffix> and returns the path.
inline std::string scratchFile(const std::uint8_t* data, std::size_t size, const char* suffix)
{
    const char* tmp = std::getenv("TMPDIR");
    const std::string path = std::string(tmp && *tmp ? tmp : "/tmp") + "/tofmpi-fuzz-" +
                             std::to_string(::getpid()) + suffix;
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        std::abort();
    if (size && std::fwrite(data, 1, size, f) != size)
        std::abort();
    std::fclose(f);
    return path;
}

/// Runs `f`; a tofmpi::Error is the expected answer to bad input, any other exception aborts.
template <typename F>
void onlyErrors(F&& f)
{
    try {
        f();
    } catch (const Error&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "FINDING: an exception other than tofmpi::Error escaped: %s\n", e.what());
        std::abort();
    }
}

} // namespace tofmpi::fuzz
