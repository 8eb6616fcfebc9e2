#include "quality_scanner.h"

#include "io/recording.h"

#include <opencv2/core/utility.hpp>

#include <exception>

namespace tofmpi::gui {

QualityScanner::QualityScanner(QObject* parent) : BackgroundScan(3000, parent)
{
    qRegisterMetaType<tofmpi::ResultSummary>("tofmpi::ResultSummary");
    qRegisterMetaType<tofmpi::QualityScanReport>("tofmpi::QualityScanReport");
    // OpenCV's thread pool inherits the scheduling of the thread that starts it: start it here,
    // at normal priority, before any idle-priority worker can.
    cv::parallel_for_(cv::Range(0, 2), [](const cv::Range&) {});
}

void QualityScanner::start(std::shared_ptr<const tofmpi::Recording> recording,
                           std::vector<tofmpi::QualityScanItem> items, int jobs)
{
    cancel();
    if (!recording || items.empty())
        return;
    tofmpi::QualityScanParams params;
    params.items = std::move(items);
    params.jobs = jobs;
    params.background = true;
    const int total = int(params.items.size());
    launch(total, [recording = std::move(recording), params = std::move(params)](const Post& post,
                                                                                const std::atomic<bool>& stop) {
        tofmpi::QualityScanReport report;
        try {
            report = tofmpi::scanQuality(
                *recording, params,
                [&](int frame, const tofmpi::ResultSummary& s) {
                    post([frame, s](BackgroundScan& b) {
                        auto& q = static_cast<QualityScanner&>(b);
                        Q_EMIT q.frameScanned(frame, s);
                        q.itemDone();
                    });
                },
                [&stop] { return stop.load(); });
        } catch (const std::exception&) { // bad parameters: reported as one failed scan
            report.failed = int(params.items.size());
            report.cancelled = true;
        }
        if (stop.load())
            return; // cancelled: cancel() reported the end
        post([report](BackgroundScan& b) {
            auto& q = static_cast<QualityScanner&>(b);
            q.endRun();
            Q_EMIT q.finished(report);
        });
    });
}

} // namespace tofmpi::gui
