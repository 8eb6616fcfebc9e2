#include "review/quality_scan.h"

#include "common/error.h"
#include "groundtruth/groundtruth.h"
#include "io/recording.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#ifdef __linux__
#include <sched.h>
#endif

namespace tofmpi {

void QualityScanParams::validate(int frameCount) const
{
    if (jobs < 1 || jobs > 256)
        throwUsageError("quality scan: jobs must be 1..256, not " + std::to_string(jobs));
    for (const QualityScanItem& item : items) {
        if (item.frame < 0 || item.frame >= frameCount)
            throwUsageError("quality scan: frame " + std::to_string(item.frame) + " is not in the recording (" +
                            std::to_string(frameCount) + " frames)");
        item.params.validate();
    }
}

bool summaryIsCurrent(const ReviewProject& project, int index)
{
    const ResultSummary& s = project.frame(index).summary;
    if (!s.valid && s.error.empty())
        return false; // never computed
    return !s.paramsHash.empty() && s.paramsHash == project.paramsFingerprintFor(index);
}

std::vector<QualityScanItem> qualityScanItems(const ReviewProject& project, bool all)
{
    std::vector<QualityScanItem> items;
    for (int i = 0; i < project.frameCount(); ++i)
        if (all || !summaryIsCurrent(project, i))
            items.push_back({i, project.paramsFor(i)});
    return items;
}

void lowerCurrentThreadPriority()
{
#ifdef __linux__
    // SCHED_IDLE: runs only when a core would otherwise idle. Lowering needs no privilege;
    // when it is refused anyway the scan still runs, at normal priority.
    sched_param none{};
    none.sched_priority = 0;
    (void)sched_setscheduler(0, SCHED_IDLE, &none);
#endif
}

namespace {

ResultSummary frameQuality(const Recording& recording, const QualityScanItem& item, const CancelCheck& cancelled)
{
    const std::string where = recording.info().path + ": frame " + std::to_string(item.frame);
    auto failed = [&](const std::string& why) {
        return failedSummary(why.find(where) == std::string::npos ? where + ": " + why : why, &item.params);
    };
    try {
        const Frame frame = recording.readFrame(item.frame);
        return summarizeResult(computeGroundTruth(frame, item.params, cancelled));
    } catch (const Cancelled&) {
        throw;
    } catch (const NoFloorError& e) {
        return failed(std::string("no floor: ") + e.what());
    } catch (const std::exception& e) {
        return failed(e.what());
    }
}
} // namespace

QualityScanReport scanQuality(const Recording& recording, const QualityScanParams& p,
                              const std::function<void(int, const ResultSummary&)>& done,
                              const CancelCheck& cancelled)
{
    p.validate(recording.frameCount());
    const auto t0 = std::chrono::steady_clock::now();
    QualityScanReport report;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex; // done() and the report
    std::exception_ptr error;
    auto shouldStop = [&] {
        if (!stop && cancelled && cancelled())
            stop = true;
        return stop.load();
    };
    auto worker = [&] {
        if (p.background)
            lowerCurrentThreadPriority();
        for (;;) {
            if (shouldStop())
                return;
            const std::size_t k = next++;
            if (k >= p.items.size())
                return;
            const QualityScanItem& item = p.items[k];
            ResultSummary s;
            try {
                s = frameQuality(recording, item, shouldStop);
            } catch (const Cancelled&) {
                return;
            }
            const std::lock_guard<std::mutex> lock(mutex);
            (s.valid ? report.computed : report.failed) += 1;
            if (done && !error) {
                try {
                    done(item.frame, s);
                } catch (...) { // the caller's failure ends the scan and is rethrown
                    error = std::current_exception();
                    stop = true;
                }
            }
        }
    };
    const int threads = int(std::min<std::size_t>(std::size_t(p.jobs), std::max<std::size_t>(1, p.items.size())));
    if (threads <= 1 && !p.background) { // a background scan never lowers the caller's thread
        worker();
    } else {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t)
            pool.emplace_back(worker);
        for (std::thread& t : pool)
            t.join();
    }
    if (error)
        std::rethrow_exception(error);
    report.cancelled = stop && report.computed + report.failed < int(p.items.size());
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
}

} // namespace tofmpi
