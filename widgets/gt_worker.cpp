#include "gt_worker.h"

#include <QMetaObject>

#include <exception>

namespace tofmpi::gui {

GtDisplay makeGtDisplay(const tofmpi::GroundTruthResult& r, const tofmpi::CameraModel& camera)
{
    GtDisplay d;
    cv::Mat gt;
    r.depth.convertTo(gt, CV_32FC1);
    d.cloud = tofmpi::depthToCloud(gt, camera);
    d.labels = cv::Mat(r.depth.size(), CV_8UC1, cv::Scalar(kClassOther));
    if (!r.looseMask.empty())
        d.labels.setTo(kClassLoose, r.looseMask);
    if (!r.floorMask.empty())
        d.labels.setTo(kClassFloor, r.floorMask);
    if (!r.tightMask.empty())
        d.labels.setTo(kClassTight, r.tightMask);
    d.planes.push_back(planePatch(r.loose.plane, d.cloud, r.looseMask, QColor(255, 160, 40)));
    d.planes.push_back(planePatch(r.tight.plane, d.cloud, r.floorMask, QColor(80, 220, 80)));
    d.planes[0].bandM = float(r.params.looseThresholdM); // the inlier bands, outlined in 3D
    d.planes[1].bandM = float(r.params.tightThresholdM);
    d.axis = floorAxisArrow(d.planes.back(), r.axis.vector, d.cloud, r.floorMask);
    return d;
}

GroundTruthWorker::GroundTruthWorker(QObject* parent) : QObject(parent)
{
    thread_ = std::thread([this] { run(); });
}

GroundTruthWorker::~GroundTruthWorker()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        pending_.reset();
    }
    latest_.fetch_add(1); // cancels the running job at its next checkpoint
    wake_.notify_all();
    thread_.join();
}

std::uint64_t GroundTruthWorker::request(int frameIndex, std::shared_ptr<const tofmpi::Frame> frame,
                                         const tofmpi::GroundTruthParams& params)
{
    Job job;
    job.frameIndex = frameIndex;
    job.frame = std::move(frame);
    job.params = params;
    job.requested = std::chrono::steady_clock::now();
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job.id = latest_.fetch_add(1) + 1;
        if (pending_)
            coalesced_.fetch_add(1);
        pending_ = std::move(job);
    }
    wake_.notify_one();
    setBusy(true);
    return latest_.load();
}

void GroundTruthWorker::cancelAll()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_.reset();
    }
    latest_.fetch_add(1);
    setBusy(false);
}

void GroundTruthWorker::setBusy(bool busy)
{
    if (busy == busy_)
        return;
    busy_ = busy;
    Q_EMIT busyChanged(busy);
}

void GroundTruthWorker::run()
{
    for (;;) {
        Job job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
            if (stop_)
                return;
            job = std::move(*pending_);
            pending_.reset();
        }
        GtOutcome outcome;
        outcome.id = job.id;
        outcome.frameIndex = job.frameIndex;
        outcome.params = job.params;
        outcome.requested = job.requested;
        const auto t0 = std::chrono::steady_clock::now();
        const std::uint64_t id = job.id;
        try {
            auto result = std::make_shared<tofmpi::GroundTruthResult>(tofmpi::computeGroundTruth(
                *job.frame, job.params, [this, id] { return latest_.load() != id; }));
            if (latest_.load() != id)
                throw tofmpi::Cancelled();
            outcome.display = std::make_shared<GtDisplay>(makeGtDisplay(*result, job.frame->camera));
            outcome.result = std::move(result);
        } catch (const tofmpi::Cancelled&) {
            cancelledRuns_.fetch_add(1);
            continue;
        } catch (const std::exception& e) {
            outcome.error = QString::fromStdString(e.what());
        }
        outcome.computeMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (latest_.load() != id)
            continue; // superseded while finishing
        QMetaObject::invokeMethod(
            this, [this, o = std::move(outcome)]() mutable { deliver(std::move(o)); },
            Qt::QueuedConnection);
    }
}

void GroundTruthWorker::deliver(GtOutcome outcome)
{
    if (outcome.id != latest_.load())
        return; // a newer request was made after this one finished
    setBusy(false);
    Q_EMIT finished(outcome);
}

} // namespace tofmpi::gui
