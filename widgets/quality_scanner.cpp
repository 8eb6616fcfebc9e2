#include "quality_scanner.h"

#include "io/recording.h"

#include <QMetaObject>

#include <opencv2/core/utility.hpp>

#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace tofmpi::gui {

struct QualityScanner::Channel {
    std::mutex mutex;
    QualityScanner* target = nullptr; ///< null once the scanner is gone
    std::atomic<int> threads{0};      ///< scan threads still running
};

QualityScanner::QualityScanner(QObject* parent) : QObject(parent), channel_(std::make_shared<Channel>())
{
    qRegisterMetaType<tofmpi::ResultSummary>("tofmpi::ResultSummary");
    qRegisterMetaType<tofmpi::QualityScanReport>("tofmpi::QualityScanReport");
    channel_->target = this;
    // OpenCV's thread pool inherits the scheduling of the thread that starts it: start it here,
    // at normal priority, before any idle-priority worker can.
    cv::parallel_for_(cv::Range(0, 2), [](const cv::Range&) {});
}

QualityScanner::~QualityScanner()
{
    if (stop_)
        *stop_ = true;
    {
        const std::lock_guard<std::mutex> lock(channel_->mutex);
        channel_->target = nullptr;
    }
    // A bounded wait (the program may be ending): a stopped scan leaves within a frame.
    for (int i = 0; i < 600 && channel_->threads.load() > 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void QualityScanner::cancel()
{
    const bool was = running_;
    ++generation_; // whatever is still queued for the GUI thread is dropped
    if (stop_)
        *stop_ = true;
    stop_.reset();
    running_ = false;
    if (was)
        Q_EMIT runningChanged(false);
}

void QualityScanner::start(std::shared_ptr<const tofmpi::Recording> recording,
                           std::vector<tofmpi::QualityScanItem> items, int jobs)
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
    tofmpi::QualityScanParams params;
    params.items = std::move(items);
    params.jobs = jobs;
    params.background = true;
    ++channel_->threads;
    std::thread([channel = channel_, generation, stop, recordingIn = std::move(recording),
                 params = std::move(params)]() mutable {
        struct Leaving { // counted down however the thread ends
            Channel& c;
            ~Leaving() { --c.threads; }
        } leaving{*channel};
        // Released before `leaving` counts the thread out (the scanner's destructor waits for that).
        const std::shared_ptr<const tofmpi::Recording> recording = std::move(recordingIn);
        // Everything reaches the GUI thread queued; there the generation says whether it is still
        // wanted. The channel's mutex keeps the scanner alive while a post is being made.
        auto post = [&channel, generation](auto fn) {
            const std::lock_guard<std::mutex> lock(channel->mutex);
            if (QualityScanner* q = channel->target)
                QMetaObject::invokeMethod(
                    q, [q, generation, fn] {
                        if (q->generation_ == generation)
                            fn(*q);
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
            return; // cancelled: cancel() reported the end
        post([report](QualityScanner& q) {
            q.stop_.reset();
            q.running_ = false;
            Q_EMIT q.runningChanged(false);
            Q_EMIT q.finished(report);
        });
    }).detach();
}

} // namespace tofmpi::gui
