// Fuzz target of the parameter parsers: ground-truth parameters from JSON (project defaults,
// --params FILE) with their validation, the camera JSON sidecar, and the text options
// (--accept-if, --shard, --frames, --split). The first byte picks the parser.

#include "fuzz_support.h"

#include "batch/accept_rule.h"
#include "batch/batch_run.h"
#include "batch/export_dataset.h"
#include "common/frame_range.h"
#include "geometry/sidecar.h"
#include "groundtruth/params.h"

#include <QJsonDocument>
#include <QJsonObject>

using namespace tofmpi;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    fuzz::onlyErrors([&] {
        switch (data[0] % 6) {
        case 0: {
            const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
            const GroundTruthParams p = paramsFromJson(o, "params.json");
            p.validate();
            (void)paramsToJson(p);
            break;
        }
        case 1:
            (void)readCameraJson(fuzz::scratchFile(data + 1, size - 1, ".camera.json"));
            break;
        case 2: {
            const AcceptRule r = parseAcceptRule(text);
            ResultSummary s;
            s.valid = true;
            s.validPoints = 100;
            (void)r.accepts(s);
            break;
        }
        case 3:
            (void)parseShard(text);
            break;
        case 4:
            (void)parseFrameRange(text, 1 + int(size % 1000));
            break;
        default: {
            int a = 0, b = 0;
            parseSplit(text, a, b);
            break;
        }
        }
    });
    return 0;
}
