// Fuzz target of the review project file: ReviewProject::load, then every query the studio
// makes of a loaded project, and its JSON written back.

#include "fuzz_support.h"

#include "review/project.h"

#include <QJsonObject>

using namespace tofmpi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = fuzz::scratchFile(data, size, ".tofmpi.json");
    fuzz::onlyErrors([&] {
        const ReviewProject p = ReviewProject::load(path);
        (void)p.counts();
        (void)p.nextPending(-1);
        for (int i = 0; i < p.frameCount() && i < 64; ++i)
            (void)p.paramsFor(i);
        (void)p.toJson();
    });
    return 0;
}
