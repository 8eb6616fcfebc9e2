#pragma once
/// @file progress.h
/// Progress of the batch commands on stderr: a bar redrawn in place on a terminal (frames per
/// second, time left), plain lines (every 10 % or 10 s) when stderr is not a terminal (logs of a
/// cluster job), nothing with --quiet.

#include <chrono>
#include <string>

namespace tofmpi::cli {

class ProgressMeter {
public:
    ProgressMeter(std::string label, bool quiet);
    /// `resumed` of `done` came from an earlier run (not counted in the rate).
    void update(int done, int total, int failed, int resumed, double elapsedS);
    /// Ends the bar's line on a terminal.
    void finish();
    /// A message (a failed frame) on its own line, not through the bar.
    void message(const std::string& text);

private:
    std::string line(int done, int total, int failed, int resumed, double elapsedS) const;
    std::string label_;
    bool quiet_, terminal_;
    bool drawn_ = false;
    int lastPercentStep_ = -1;
    std::chrono::steady_clock::time_point lastDraw_{}, lastLine_{};
};

} // namespace tofmpi::cli
