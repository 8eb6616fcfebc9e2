#pragma once
/// @file gt_worker.h
/// Runs tofmpi::computeGroundTruth on a worker thread for the studio's live preview. Requests
/// are coalesced: a new request replaces the one waiting, and the run in progress is cancelled
/// (through the engine's CancelCheck) when it is no longer the latest. Only the latest
/// request's outcome is delivered, on the GUI thread; stale outcomes are dropped.

#include "cloud_view.h"

#include "groundtruth/groundtruth.h"
#include "io/frame.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace tofmpi::gui {

/// What the 3D view shows of a ground truth: its cloud, the per-pixel PointClass labels and
/// the loose and tight plane patches (made on the worker thread too).
struct GtDisplay {
    tofmpi::PointCloud cloud;
    cv::Mat labels;
    std::vector<PlanePatch> planes;
    AxisArrow axis; ///< the floor's up axis, on the floor patch
};
/// The display of `result` for a frame seen with `camera`.
GtDisplay makeGtDisplay(const tofmpi::GroundTruthResult& result, const tofmpi::CameraModel& camera);

/// What a request produced.
struct GtOutcome {
    std::uint64_t id = 0;
    int frameIndex = -1;
    tofmpi::GroundTruthParams params;
    std::shared_ptr<const tofmpi::GroundTruthResult> result; ///< null when the run failed
    std::shared_ptr<const GtDisplay> display;                ///< with the result
    QString error;                                           ///< message of a failed run
    std::chrono::steady_clock::time_point requested;         ///< when request() was called
    double computeMs = 0;                                    ///< engine time of this run
};

class GroundTruthWorker : public QObject {
    Q_OBJECT
public:
    explicit GroundTruthWorker(QObject* parent = nullptr);
    ~GroundTruthWorker() override;

    /// Asks for the ground truth of `frame` with `params`; returns the request's id. Any
    /// waiting request is dropped and a running one cancelled.
    std::uint64_t request(int frameIndex, std::shared_ptr<const tofmpi::Frame> frame,
                          const tofmpi::GroundTruthParams& params);
    /// Drops the waiting request and cancels the running one (nothing is delivered).
    void cancelAll();
    /// True from request() until its outcome is delivered (or cancelAll()).
    bool busy() const { return busy_; }
    std::uint64_t latestId() const { return latest_.load(); }
    /// Runs that were abandoned half-way because a newer request came (for the tests).
    int cancelledRuns() const { return cancelledRuns_.load(); }
    /// Requests that never ran because a newer one replaced them while they waited.
    int coalescedRequests() const { return coalesced_.load(); }

Q_SIGNALS:
    /// The latest request's outcome (GUI thread).
    void finished(const tofmpi::gui::GtOutcome& outcome);
    void busyChanged(bool busy);

private:
    struct Job {
        std::uint64_t id = 0;
        int frameIndex = -1;
        std::shared_ptr<const tofmpi::Frame> frame;
        tofmpi::GroundTruthParams params;
        std::chrono::steady_clock::time_point requested;
    };
    void run();
    void deliver(GtOutcome outcome);
    void setBusy(bool busy);

    std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<Job> pending_;
    bool stop_ = false;
    std::atomic<std::uint64_t> latest_{0};
    std::atomic<int> cancelledRuns_{0};
    std::atomic<int> coalesced_{0};
    bool busy_ = false;
    std::thread thread_;
};

} // namespace tofmpi::gui
