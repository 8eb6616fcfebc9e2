#pragma once
/// @file background_scan.h
/// What the studio's background scans (quality_scanner.h, model_scanner.h) share: a detached
/// thread whose results reach the GUI thread queued, one at a time, and are dropped once the
/// scan was cancelled or replaced (a generation count) or the scanner is gone. The GUI thread
/// never waits for the thread (an idle-priority thread on a loaded machine, or a forward pass,
/// may take long to notice a cancel); the thread owns what it works on, and releases it before
/// it counts itself out, which the destructor waits for (bounded: the program may be ending).

#include <QObject>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace tofmpi::gui {

class BackgroundScan : public QObject {
    Q_OBJECT
public:
    /// `exitWaitMs`: how long the destructor waits for a stopped thread to end.
    explicit BackgroundScan(int exitWaitMs, QObject* parent = nullptr);
    ~BackgroundScan() override;

    /// Stops the scan (nothing is delivered after this returns; its thread ends on its own).
    void cancel();
    bool running() const { return running_; }
    int total() const { return total_; }
    int done() const { return done_; }

    struct Channel;
    /// Runs a function on the GUI thread with the scanner, unless the scan is no longer wanted.
    using Post = std::function<void(std::function<void(BackgroundScan&)>)>;

Q_SIGNALS:
    void progress(int done, int total);
    void runningChanged(bool running);

protected:
    /// Cancels a running scan and starts `work(post, stop)` on a detached thread for `total`
    /// items. `work` (and what it holds) is destroyed on that thread before it ends.
    void launch(int total, std::function<void(const Post& post, const std::atomic<bool>& stop)> work);
    /// On the GUI thread, in a posted function: one more item done (emits progress).
    void itemDone();
    /// On the GUI thread, in a posted function: the scan ended by itself.
    void endRun();

private:
    std::shared_ptr<Channel> channel_;
    std::shared_ptr<std::atomic<bool>> stop_;
    std::uint64_t generation_ = 0;
    bool running_ = false;
    int total_ = 0, done_ = 0;
    int exitWaitMs_ = 3000;
};

} // namespace tofmpi::gui
