#pragma once
/// @file quality_scanner.h
/// The studio's quality scan (review/quality_scan.h) on a background thread: the ground-truth
/// summary of every frame the project lacks (or holds for other parameters), for the triage
/// table. Its workers run at idle priority, so that the live preview of the frame on screen
/// keeps its cores. Results arrive on the GUI thread, one signal per frame; a scan that was
/// cancelled or replaced delivers nothing more. The GUI thread never waits for the workers
/// (idle threads on a loaded machine may take long to notice): a cancelled scan's thread keeps
/// its own reference to the recording and ends by itself.

#include "review/quality_scan.h"

#include <QObject>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace tofmpi::gui {

class QualityScanner : public QObject {
    Q_OBJECT
public:
    explicit QualityScanner(QObject* parent = nullptr);
    ~QualityScanner() override;

    /// Scans `items` of `recording`. A running scan is cancelled first.
    void start(std::shared_ptr<const tofmpi::Recording> recording, std::vector<tofmpi::QualityScanItem> items,
               int jobs = 2);
    /// Stops the scan (nothing is delivered after this returns; its thread ends on its own).
    void cancel();
    bool running() const { return running_; }
    int total() const { return total_; }
    int done() const { return done_; }

    /// Where the workers post to: cleared (under its mutex) when the scanner is destroyed.
    struct Channel;

Q_SIGNALS:
    void frameScanned(int frame, const tofmpi::ResultSummary& summary);
    void progress(int done, int total);
    /// The scan ended by itself (not when cancel() was called).
    void finished(const tofmpi::QualityScanReport& report);
    void runningChanged(bool running);

private:
    std::shared_ptr<Channel> channel_;
    std::shared_ptr<std::atomic<bool>> stop_;
    std::uint64_t generation_ = 0;
    bool running_ = false;
    int total_ = 0, done_ = 0;
};

} // namespace tofmpi::gui
