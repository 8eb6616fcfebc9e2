#pragma once
/// @file quality_scanner.h
/// The studio's quality scan (review/quality_scan.h) on a background thread: the ground-truth
/// summary of every frame the project lacks (or holds for other parameters), for the triage
/// table. Its workers run at idle priority, so that the live preview of the frame on screen
/// keeps its cores. Results arrive on the GUI thread, one signal per frame; a scan that was
/// cancelled or replaced delivers nothing more.

#include "review/quality_scan.h"

#include <QObject>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace tofmpi::gui {

class QualityScanner : public QObject {
    Q_OBJECT
public:
    explicit QualityScanner(QObject* parent = nullptr);
    ~QualityScanner() override;

    /// Scans `items` of `recording`, which must stay alive until finished() or cancel()
    /// returned. A running scan is cancelled first.
    void start(const tofmpi::Recording* recording, std::vector<tofmpi::QualityScanItem> items, int jobs = 2);
    /// Stops the scan and waits for its threads (nothing is delivered after this returns).
    void cancel();
    bool running() const { return running_; }
    int total() const { return total_; }
    int done() const { return done_; }

Q_SIGNALS:
    void frameScanned(int frame, const tofmpi::ResultSummary& summary);
    void progress(int done, int total);
    /// The scan ended by itself (not when cancel() was called).
    void finished(const tofmpi::QualityScanReport& report);
    void runningChanged(bool running);

private:
    void join();

    std::thread thread_;
    std::shared_ptr<std::atomic<bool>> stop_;
    std::uint64_t generation_ = 0;
    bool running_ = false;
    int total_ = 0, done_ = 0;
};

} // namespace tofmpi::gui
