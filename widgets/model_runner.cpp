#include "model_runner.h"

#include "review/model_scan.h"

#include "common/error.h"
#include "model/fpn.h"
#include "model/inference.h"
#include "model/model_file.h"

#include <QFileInfo>
#include <QMetaObject>

#include <algorithm>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

namespace tofmpi::gui {

struct ModelRunner::Impl {
    struct Job {
        std::uint64_t id = 0;
        int frameIndex = -1;
        std::shared_ptr<const tofmpi::Frame> frame;
        std::vector<std::pair<QString, std::shared_ptr<tofmpi::CorrectionModel>>> runs; ///< the active first
    };
    std::mutex mutex;
    /// One forward pass at a time on the model (shared with the correctors handed out, which may
    /// outlive the runner).
    std::shared_ptr<std::mutex> runMutex = std::make_shared<std::mutex>();
    std::condition_variable wake;
    std::optional<Job> pending;
    bool stop = false;
    std::atomic<std::uint64_t> latest{0};
    struct Loaded {
        QString path, description;
        std::shared_ptr<tofmpi::CorrectionModel> model;
        std::string fingerprint; ///< of the file as it was loaded (modelFingerprint)
    };
    std::vector<Loaded> models; // GUI thread; the active one is last
    const Loaded* active() const { return models.empty() ? nullptr : &models.back(); }
    std::thread thread;
};

ModelRunner::ModelRunner(QObject* parent) : QObject(parent), d_(std::make_unique<Impl>())
{
    d_->thread = std::thread([this] {
        for (;;) {
            Impl::Job job;
            {
                std::unique_lock<std::mutex> lock(d_->mutex);
                d_->wake.wait(lock, [this] { return d_->stop || d_->pending.has_value(); });
                if (d_->stop)
                    return;
                job = std::move(*d_->pending);
                d_->pending.reset();
            }
            for (std::size_t k = 0; k < job.runs.size() && d_->latest.load() == job.id; ++k) {
                ModelOutcome o;
                o.id = job.id;
                o.frameIndex = job.frameIndex;
                o.modelPath = job.runs[k].first;
                o.last = k + 1 == job.runs.size();
                const auto t0 = std::chrono::steady_clock::now();
                try {
                    std::lock_guard<std::mutex> run(*d_->runMutex);
                    o.corrected = tofmpi::correctFrame(*job.runs[k].second, *job.frame);
                    if (d_->latest.load() == job.id)
                        o.cloud = std::make_shared<const tofmpi::PointCloud>(
                            tofmpi::depthToCloud(o.corrected, job.frame->camera));
                } catch (const std::exception& e) {
                    o.error = QString::fromStdString(e.what());
                }
                o.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                if (d_->latest.load() != job.id)
                    break;
                QMetaObject::invokeMethod(this, [this, o = std::move(o)]() mutable { deliver(std::move(o)); },
                                          Qt::QueuedConnection);
            }
        }
    });
}

ModelRunner::~ModelRunner()
{
    {
        std::lock_guard<std::mutex> lock(d_->mutex);
        d_->stop = true;
        d_->pending.reset();
    }
    d_->wake.notify_all();
    d_->thread.join(); // waits for a forward pass in progress
}

bool ModelRunner::load(const QString& path, QString* error, int threads)
{
    try {
        torch::set_num_threads(threads);
        // Hashed before loading: a file rewritten meanwhile (a training's next checkpoint) gets a
        // new fingerprint at its next load, never this one.
        std::string fingerprint = tofmpi::modelFingerprint(path.toStdString());
        auto model = std::make_shared<tofmpi::CorrectionModel>(tofmpi::CorrectionModel::load(path.toStdString()));
        const QString kept = applyPrecision(*model, path);
        if (!kept.isEmpty() && error)
            *error = kept; // loaded, in float: said, not an error
        cancelAll();
        d_->models.erase(std::remove_if(d_->models.begin(), d_->models.end(),
                                        [&](const Impl::Loaded& m) { return m.path == path; }),
                         d_->models.end());
        d_->models.push_back({path, QString::fromStdString(model->description()), std::move(model), std::move(fingerprint)});
        Q_EMIT modelsChanged();
        return true;
    } catch (const std::exception& e) {
        if (error)
            *error = QString::fromStdString(e.what());
        return false;
    }
}

QString ModelRunner::applyPrecision(tofmpi::CorrectionModel& model, const QString& path) const
{
    try {
        model.setPrecision(bf16_ ? tofmpi::InferencePrecision::BFloat16 : tofmpi::InferencePrecision::Float32);
    } catch (const std::exception& e) {
        model.setPrecision(tofmpi::InferencePrecision::Float32);
        return tr("%1 runs in float: %2").arg(QFileInfo(path).fileName(), QString::fromStdString(e.what()));
    }
    return {};
}

bool ModelRunner::fastInferenceAvailable() { return tofmpi::cpuHasNativeBFloat16(); }

QString ModelRunner::setFastInference(bool bf16)
{
    bf16_ = bf16;
    cancelAll();
    QStringList kept;
    for (Impl::Loaded& m : d_->models) {
        // A new model object (sharing the float weights): a run in progress, or a histogram
        // that holds the old one, goes on in the precision it started with.
        auto model = std::make_shared<tofmpi::CorrectionModel>(*m.model);
        const QString k = applyPrecision(*model, m.path);
        if (!k.isEmpty())
            kept << k;
        m.model = std::move(model);
        m.description = QString::fromStdString(m.model->description());
    }
    Q_EMIT modelsChanged();
    return kept.join(QLatin1Char('\n'));
}

void ModelRunner::unload()
{
    if (d_->models.empty())
        return;
    cancelAll();
    d_->models.pop_back();
    Q_EMIT modelsChanged();
}

bool ModelRunner::setActive(const QString& path)
{
    const auto it = std::find_if(d_->models.begin(), d_->models.end(),
                                 [&](const Impl::Loaded& m) { return m.path == path; });
    if (it == d_->models.end())
        return false;
    if (it + 1 != d_->models.end()) {
        cancelAll();
        std::rotate(it, it + 1, d_->models.end());
        Q_EMIT modelsChanged();
    }
    return true;
}

QStringList ModelRunner::modelPaths() const
{
    QStringList paths;
    for (const auto& m : d_->models)
        paths << m.path;
    return paths;
}

bool ModelRunner::hasModel() const { return d_->active() != nullptr; }
QString ModelRunner::modelPath() const { return d_->active() ? d_->active()->path : QString(); }
std::string ModelRunner::modelKey() const
{
    const Impl::Loaded* a = d_->active();
    return a ? tofmpi::modelErrorKey(a->fingerprint, a->model->precision() == tofmpi::InferencePrecision::BFloat16)
             : std::string();
}
QString ModelRunner::description() const { return d_->active() ? d_->active()->description : QString(); }

QString ModelRunner::descriptionOf(const QString& path) const
{
    for (const auto& m : d_->models)
        if (m.path == path)
            return m.description;
    return {};
}

std::uint64_t ModelRunner::request(int frameIndex, std::shared_ptr<const tofmpi::Frame> frame, const QStringList& also,
                                   bool withActive)
{
    const Impl::Loaded* active = d_->active();
    if (!active || !frame)
        return 0;
    Impl::Job job{0, frameIndex, std::move(frame), {}};
    if (withActive)
        job.runs.emplace_back(active->path, active->model);
    for (const QString& path : also)
        for (const Impl::Loaded& m : d_->models)
            if (m.path == path && path != active->path)
                job.runs.emplace_back(m.path, m.model);
    if (job.runs.empty())
        return 0;
    {
        std::lock_guard<std::mutex> lock(d_->mutex);
        job.id = d_->latest.fetch_add(1) + 1;
        d_->pending = std::move(job);
    }
    d_->wake.notify_one();
    setBusy(true);
    return d_->latest.load();
}

namespace {
/// Runs `model` on a frame from any thread, one forward pass at a time with the worker.
std::function<cv::Mat(const tofmpi::Frame&)> correctorOf(std::shared_ptr<tofmpi::CorrectionModel> model,
                                                          std::shared_ptr<std::mutex> runMutex)
{
    return [model = std::move(model), runMutex = std::move(runMutex)](const tofmpi::Frame& frame) {
        if (!runMutex) // a forward pass of its own, beside the worker's (the model is only read)
            return tofmpi::correctFrame(*model, frame);
        std::lock_guard<std::mutex> run(*runMutex);
        return tofmpi::correctFrame(*model, frame);
    };
}
} // namespace

std::function<cv::Mat(const tofmpi::Frame&)> ModelRunner::activeCorrector() const
{
    return d_->active() ? correctorOf(d_->active()->model, d_->runMutex) : nullptr;
}

std::function<cv::Mat(const tofmpi::Frame&)> ModelRunner::backgroundCorrector() const
{
    return d_->active() ? correctorOf(d_->active()->model, nullptr) : nullptr;
}

std::vector<std::pair<QString, std::function<cv::Mat(const tofmpi::Frame&)>>> ModelRunner::allCorrectors() const
{
    std::vector<std::pair<QString, std::function<cv::Mat(const tofmpi::Frame&)>>> out;
    for (auto it = d_->models.rbegin(); it != d_->models.rend(); ++it) // the active one is last
        out.emplace_back(it->path, correctorOf(it->model, d_->runMutex));
    return out;
}

void ModelRunner::cancelAll()
{
    {
        std::lock_guard<std::mutex> lock(d_->mutex);
        d_->pending.reset();
    }
    d_->latest.fetch_add(1);
    setBusy(false);
}

void ModelRunner::setBusy(bool busy)
{
    if (busy == busy_)
        return;
    busy_ = busy;
    Q_EMIT busyChanged(busy);
}

void ModelRunner::deliver(ModelOutcome outcome)
{
    if (outcome.id != d_->latest.load())
        return;
    if (outcome.last)
        setBusy(false);
    Q_EMIT finished(outcome);
}

} // namespace tofmpi::gui
