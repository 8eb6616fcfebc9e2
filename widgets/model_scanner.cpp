#include "model_scanner.h"

#include "io/recording.h"

#include <exception>

namespace tofmpi::gui {

// A forward pass cannot be interrupted, and one still running while libtorch is torn down at
// exit would crash it: the destructor waits up to 30 s for it.
ModelScanner::ModelScanner(QObject* parent) : BackgroundScan(30000, parent)
{
    qRegisterMetaType<tofmpi::ModelError>("tofmpi::ModelError");
    qRegisterMetaType<tofmpi::ModelScanReport>("tofmpi::ModelScanReport");
}

void ModelScanner::start(std::shared_ptr<const tofmpi::Recording> recording, std::vector<tofmpi::QualityScanItem> items,
                         tofmpi::FrameCorrector correct, const std::string& model)
{
    cancel();
    if (!recording || items.empty() || !correct || model.empty())
        return;
    tofmpi::ModelScanParams params;
    params.items = std::move(items);
    params.model = model;
    const int total = int(params.items.size());
    launch(total, [recording = std::move(recording), params = std::move(params), correct = std::move(correct)](
                      const Post& post, const std::atomic<bool>& stop) {
        // This thread is the scan's own: at idle priority, and so is the model's thread team.
        tofmpi::lowerCurrentThreadPriority();
        tofmpi::ModelScanReport report;
        try {
            report = tofmpi::scanModelErrors(
                *recording, params, correct,
                [&](int frame, const tofmpi::ModelError& e) {
                    post([frame, e](BackgroundScan& b) {
                        auto& q = static_cast<ModelScanner&>(b);
                        Q_EMIT q.frameMeasured(frame, e);
                        q.itemDone();
                    });
                },
                [&stop] { return stop.load(); });
        } catch (const std::exception& e) { // bad parameters: the scan did not run
            report.failed = int(params.items.size());
            report.cancelled = true;
            report.error = e.what();
        }
        if (stop.load())
            return;
        post([report](BackgroundScan& b) {
            auto& q = static_cast<ModelScanner&>(b);
            q.endRun();
            Q_EMIT q.finished(report);
        });
    });
}

} // namespace tofmpi::gui
