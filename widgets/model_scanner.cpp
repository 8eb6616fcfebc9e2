#include "model_scanner.h"

#include "io/recording.h"

#include <QMetaObject>

#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

namespace tofmpi::gui {

struct ModelScanner::Channel {
    std::mutex mutex;
    ModelScanner* target = nullptr; ///< null once the scanner is gone
    std::atomic<int> threads{0};
};

ModelScanner::ModelScanner(QObject* parent) : QObject(parent), channel_(std::make_shared<Channel>())
{
    qRegisterMetaType<tofmpi::ModelError>("tofmpi::ModelError");
    qRegisterMetaType<tofmpi::ModelScanReport>("tofmpi::ModelScanReport");
    channel_->target = this;
}

ModelScanner::~ModelScanner()
{
    if (stop_)
        *stop_ = true;
    {
        const std::lock_guard<std::mutex> lock(channel_->mutex);
        channel_->target = nullptr;
    }
    // A bounded wait (the program may be ending; a forward pass cannot be interrupted, and one
    // still running while libtorch is torn down at exit would crash it).
    for (int i = 0; i < 6000 && channel_->threads.load() > 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void ModelScanner::cancel()
{
    const bool was = running_;
    ++generation_;
    if (stop_)
        *stop_ = true;
    stop_.reset();
    running_ = false;
    model_.clear();
    if (was)
        Q_EMIT runningChanged(false);
}

void ModelScanner::start(std::shared_ptr<const tofmpi::Recording> recording, std::vector<tofmpi::QualityScanItem> items,
                         tofmpi::FrameCorrector correct, const std::string& model)
{
    cancel();
    if (!recording || items.empty() || !correct || model.empty())
        return;
    const std::uint64_t generation = ++generation_;
    auto stop = std::make_shared<std::atomic<bool>>(false);
    stop_ = stop;
    total_ = int(items.size());
    done_ = 0;
    running_ = true;
    model_ = model;
    Q_EMIT runningChanged(true);
    Q_EMIT progress(0, total_);
    tofmpi::ModelScanParams params;
    params.items = std::move(items);
    params.model = model;
    params.background = true;
    ++channel_->threads;
    std::thread([channel = channel_, generation, stop, recordingIn = std::move(recording), params = std::move(params),
                 correctIn = std::move(correct)]() mutable {
        struct Leaving {
            Channel& c;
            ~Leaving() { --c.threads; }
        } leaving{*channel};
        // Owned by locals declared after `leaving`, so that the model and the recording are gone
        // before the count says the thread is (the scanner's destructor waits for that).
        const std::shared_ptr<const tofmpi::Recording> recording = std::move(recordingIn);
        const tofmpi::FrameCorrector correct = std::move(correctIn);
        auto post = [&channel, generation](auto fn) {
            const std::lock_guard<std::mutex> lock(channel->mutex);
            if (ModelScanner* q = channel->target)
                QMetaObject::invokeMethod(
                    q, [q, generation, fn] {
                        if (q->generation_ == generation)
                            fn(*q);
                    },
                    Qt::QueuedConnection);
        };
        tofmpi::ModelScanReport report;
        try {
            report = tofmpi::scanModelErrors(
                *recording, params, correct,
                [&](int frame, const tofmpi::ModelError& e) {
                    post([frame, e](ModelScanner& q) {
                        ++q.done_;
                        Q_EMIT q.frameMeasured(frame, e);
                        Q_EMIT q.progress(q.done_, q.total_);
                    });
                },
                [stop] { return stop->load(); });
        } catch (const std::exception& e) { // bad parameters: the scan did not run
            report.failed = int(params.items.size());
            report.cancelled = true;
            report.error = e.what();
        }
        if (stop->load())
            return;
        post([report](ModelScanner& q) {
            q.stop_.reset();
            q.running_ = false;
            Q_EMIT q.runningChanged(false);
            Q_EMIT q.finished(report);
        });
    }).detach();
}

} // namespace tofmpi::gui
