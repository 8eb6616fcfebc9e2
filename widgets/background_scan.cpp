#include "background_scan.h"

#include <QMetaObject>

#include <chrono>
#include <mutex>
#include <thread>

namespace tofmpi::gui {

struct BackgroundScan::Channel {
    std::mutex mutex;
    BackgroundScan* target = nullptr; ///< null once the scanner is gone
    std::atomic<int> threads{0};      ///< scan threads still running
};

BackgroundScan::BackgroundScan(int exitWaitMs, QObject* parent)
    : QObject(parent), channel_(std::make_shared<Channel>()), exitWaitMs_(exitWaitMs)
{
    channel_->target = this;
}

BackgroundScan::~BackgroundScan()
{
    if (stop_)
        *stop_ = true;
    {
        const std::lock_guard<std::mutex> lock(channel_->mutex);
        channel_->target = nullptr;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(exitWaitMs_);
    while (channel_->threads.load() > 0 && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void BackgroundScan::cancel()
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

void BackgroundScan::itemDone()
{
    ++done_;
    Q_EMIT progress(done_, total_);
}

void BackgroundScan::endRun()
{
    stop_.reset();
    running_ = false;
    Q_EMIT runningChanged(false);
}

void BackgroundScan::launch(int total, std::function<void(const Post&, const std::atomic<bool>&)> work)
{
    cancel();
    const std::uint64_t generation = ++generation_;
    auto stop = std::make_shared<std::atomic<bool>>(false);
    stop_ = stop;
    total_ = total;
    done_ = 0;
    running_ = true;
    Q_EMIT runningChanged(true);
    Q_EMIT progress(0, total_);
    ++channel_->threads;
    std::thread([channel = channel_, generation, stop, workIn = std::move(work)]() mutable {
        struct Leaving { // counted down however the thread ends
            Channel& c;
            ~Leaving() { --c.threads; }
        } leaving{*channel};
        // The channel's mutex keeps the scanner alive while a post is being made; on the GUI
        // thread the generation says whether it is still wanted.
        const Post post = [&channel, generation](std::function<void(BackgroundScan&)> fn) {
            const std::lock_guard<std::mutex> lock(channel->mutex);
            if (BackgroundScan* q = channel->target)
                QMetaObject::invokeMethod(
                    q, [q, generation, fn = std::move(fn)] {
                        if (q->generation_ == generation)
                            fn(*q);
                    },
                    Qt::QueuedConnection);
        };
        // Owned by a local declared after `leaving`: released before the thread counts itself out.
        const auto work = std::move(workIn);
        work(post, *stop);
    }).detach();
}

} // namespace tofmpi::gui
