#include "quality_scanner.h"

#include "common/error.h"
#include "io/recording.h"

#include <QMetaObject>
#include <QPointer>

#include <exception>

namespace tofmpi::gui {

QualityScanner::QualityScanner(QObject* parent) : QObject(parent)
{
    qRegisterMetaType<tofmpi::ResultSummary>("tofmpi::ResultSummary");
    qRegisterMetaType<tofmpi::QualityScanReport>("tofmpi::QualityScanReport");
}

QualityScanner::~QualityScanner() { cancel(); }

void QualityScanner::join()
{
    if (stop_)
        *stop_ = true;
    if (thread_.joinable())
        thread_.join();
    stop_.reset();
}

void QualityScanner::cancel()
{
    const bool was = running_;
    ++generation_; // whatever is still queued for the GUI thread is dropped
    join();
    running_ = false;
    if (was)
        Q_EMIT runningChanged(false);
}

void QualityScanner::start(const tofmpi::Recording* recording, std::vector<tofmpi::QualityScanItem> items, int jobs)
{
    cancel();
    if (!recording || items.empty())
        return;
    const std::uint64_t generation = ++generation_;
    auto stop = std::make_shared<std::atomic<bool>>(false);
    stop_ = stop;
    total_ = int(items.size());
    done_ = 0;
    running_ = true;
    Q_EMIT runningChanged(true);
    Q_EMIT progress(0, total_);
    QPointer<QualityScanner> self(this);
    tofmpi::QualityScanParams params;
    params.items = std::move(items);
    params.jobs = jobs;
    params.background = true;
    thread_ = std::thread([self, generation, stop, recording, params = std::move(params)] {
        // Everything reaches the GUI thread queued; there the generation says whether it is still wanted.
        auto post = [self, generation](auto fn) {
            QMetaObject::invokeMethod(
                self.data(), [self, generation, fn] {
                    if (self && self->generation_ == generation)
                        fn(*self);
                },
                Qt::QueuedConnection);
        };
        tofmpi::QualityScanReport report;
        try {
            report = tofmpi::scanQuality(
                *recording, params,
                [&](int frame, const tofmpi::ResultSummary& s) {
                    post([frame, s](QualityScanner& q) {
                        ++q.done_;
                        Q_EMIT q.frameScanned(frame, s);
                        Q_EMIT q.progress(q.done_, q.total_);
                    });
                },
                [stop] { return stop->load(); });
        } catch (const std::exception&) { // bad parameters: reported as one failed scan
            report.failed = int(params.items.size());
            report.cancelled = true;
        }
        if (stop->load())
            return; // cancel() is waiting; it reports the end itself
        post([report](QualityScanner& q) {
            if (q.thread_.joinable())
                q.thread_.join(); // its last act was this post
            q.stop_.reset();
            q.running_ = false;
            Q_EMIT q.runningChanged(false);
            Q_EMIT q.finished(report);
        });
    });
}

} // namespace tofmpi::gui
