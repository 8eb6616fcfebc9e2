#include "cli/progress.h"

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace tofmpi::cli {

ProgressMeter::ProgressMeter(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1)
{
}

std::string ProgressMeter::line(int done, int total, int failed, int resumed, double elapsedS) const
{
    const double rate = elapsedS > 0 ? double(done - resumed) / elapsedS : 0;
    const double left = rate > 0 ? double(total - done) / rate : 0;
    const int percent = total > 0 ? int(100.0 * done / total) : 100;
    char b[256];
    std::snprintf(b, sizeof b, "%d/%d frames (%d%%), %.1f frames/s, %.0f s left", done, total, percent, rate, left);
    std::string s = b;
    if (failed > 0)
        s += ", " + std::to_string(failed) + " failed";
    if (resumed > 0)
        s += ", " + std::to_string(resumed) + " done before";
    return s;
}

void ProgressMeter::update(int done, int total, int failed, int resumed, double elapsedS)
{
    if (quiet_)
        return;
    const auto now = std::chrono::steady_clock::now();
    if (terminal_) {
        if (done < total && drawn_ && now - lastDraw_ < std::chrono::milliseconds(100))
            return;
        lastDraw_ = now;
        const int width = 24;
        const int filled = total > 0 ? int(double(width) * done / total) : width;
        std::cerr << "\r" << label_ << " [" << std::string(std::size_t(filled), '#')
                  << std::string(std::size_t(width - filled), '-') << "] " << line(done, total, failed, resumed, elapsedS)
                  << "\033[K" << std::flush;
        drawn_ = true;
        return;
    }
    const int step = total > 0 ? done * 10 / total : 10;
    if (step == lastPercentStep_ && now - lastLine_ < std::chrono::seconds(10))
        return;
    lastPercentStep_ = step;
    lastLine_ = now;
    std::cerr << label_ << ": " << line(done, total, failed, resumed, elapsedS) << "\n" << std::flush;
}

void ProgressMeter::message(const std::string& text)
{
    if (terminal_ && drawn_ && !quiet_)
        std::cerr << "\r\033[K";
    std::cerr << text << "\n" << std::flush;
    drawn_ = false;
}

void ProgressMeter::finish()
{
    if (terminal_ && drawn_ && !quiet_)
        std::cerr << "\n";
    drawn_ = false;
}

} // namespace tofmpi::cli
