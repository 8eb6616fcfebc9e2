#include "common/frame_range.h"

#include "common/error.h"

#include <cctype>
#include <climits>

namespace tofmpi {

namespace {
bool parseIndex(const std::string& s, int& out)
{
    if (s.empty() || s.size() > 9)
        return false;
    for (char c : s)
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return false;
    out = std::stoi(s);
    return true;
}
} // namespace

FrameRange parseFrameRange(const std::string& text, int frameCount)
{
    if (frameCount <= 0)
        throwUsageError("the recording has no frames");
    FrameRange r{0, frameCount - 1};
    if (text.empty() || text == "all")
        return r;
    const auto dash = text.find('-');
    bool ok;
    if (dash == std::string::npos) {
        ok = parseIndex(text, r.first);
        r.last = r.first;
    } else {
        const std::string a = text.substr(0, dash), b = text.substr(dash + 1);
        ok = (a.empty() || parseIndex(a, r.first)) && (b.empty() || parseIndex(b, r.last)) &&
             !(a.empty() && b.empty());
    }
    if (!ok)
        throwUsageError("frame selection '" + text + "' is not N, A-B, A- or -B");
    if (r.first > r.last)
        throwUsageError("frame selection '" + text + "' is empty (first > last)");
    if (r.last >= frameCount)
        throwUsageError("frame selection '" + text + "' goes past the last frame " +
                        std::to_string(frameCount - 1));
    return r;
}

} // namespace tofmpi
