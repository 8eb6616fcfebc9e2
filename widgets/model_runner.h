#pragma once
/// @file model_runner.h
/// Runs correction models (tofmpi::CorrectionModel: tofmpi model files, training checkpoints or
/// TorchScript) on frames on a worker thread for the studio. Several models can be loaded; one
/// is active, and requests run it. The latest request wins: a waiting request is replaced, and
/// cancelAll() or a newer request drops the outcome of the run in progress (a forward pass
/// itself cannot be interrupted: the worker finishes it and throws the result away). The
/// corrected cloud is built on the worker too. libtorch stays out of this header.

#include "geometry/cloud.h"
#include "io/frame.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace tofmpi {
class CorrectionModel;
}

namespace tofmpi::gui {

struct ModelOutcome {
    std::uint64_t id = 0;
    int frameIndex = -1;
    QString modelPath;
    cv::Mat corrected; ///< CV_32FC1 mm (0 where the input was invalid); empty on error
    std::shared_ptr<const tofmpi::PointCloud> cloud; ///< the corrected depth back-projected
    double ms = 0;     ///< inference time
    QString error;
    /// The last outcome of its request (a request can run the active model and others after it).
    bool last = true;
};

class ModelRunner : public QObject {
    Q_OBJECT
public:
    explicit ModelRunner(QObject* parent = nullptr);
    ~ModelRunner() override;

    /// Loads a model and makes it the active one (a model of the same path is loaded again);
    /// false with the message (naming the file) in *error when it cannot be loaded. Loaded but
    /// kept in float while fast inference is on: true, and *error says why.
    /// `threads`: libtorch's CPU threads.
    bool load(const QString& path, QString* error, int threads = 2);
    /// Removes the active model; the most recently loaded other one becomes active.
    void unload();
    bool hasModel() const;
    /// The loaded models' paths, in the order they were loaded.
    QStringList modelPaths() const;
    /// Makes a loaded model the active one (false when `path` is not loaded).
    bool setActive(const QString& path);
    /// The active model's path ("" when none).
    QString modelPath() const;
    /// What the active model's errors are kept under in review projects (modelErrorKey of the
    /// file's fingerprint when it was loaded and the precision it runs in; "" when none).
    std::string modelKey() const;
    /// "resnet18 FPN (tofmpi model)", "TorchScript", of the active model or of `path`.
    QString description() const;
    QString descriptionOf(const QString& path) const;

    /// Runs the active model on `frame` (the frame's number `frameIndex`; not when
    /// `withActive` is false), then the loaded models of `also` (others are skipped); one
    /// outcome per model, in that order, with the same id. Returns the id (0: nothing to run).
    std::uint64_t request(int frameIndex, std::shared_ptr<const tofmpi::Frame> frame, const QStringList& also = {},
                          bool withActive = true);
    /// A function that runs the active model (held by the function) on a frame, from any
    /// thread, one forward pass at a time with the worker. For batch work on a thread of its own.
    std::function<cv::Mat(const tofmpi::Frame&)> activeCorrector() const;
    /// The same without waiting for the worker's forward passes: for a background thread at
    /// idle priority (the thread team of its passes inherits that priority), so that it never
    /// delays a preview. Costs a second pass's memory while both run.
    std::function<cv::Mat(const tofmpi::Frame&)> backgroundCorrector() const;
    /// The same for every loaded model, the active one first: (path, corrector).
    std::vector<std::pair<QString, std::function<cv::Mat(const tofmpi::Frame&)>>> allCorrectors() const;
    /// Runs every loaded model, and those loaded later, in bfloat16 (true) or float. Models
    /// that cannot run in bfloat16 (CorrectionModel::setPrecision) stay in float: the returned
    /// text names them and says why ("" when every model took it).
    QString setFastInference(bool bf16);
    bool fastInference() const { return bf16_; }
    /// Whether this CPU computes bfloat16 natively (else setFastInference(true) keeps float).
    static bool fastInferenceAvailable();
    /// Drops the waiting request and the outcome of the run in progress.
    void cancelAll();
    bool busy() const { return busy_; }

Q_SIGNALS:
    void finished(const tofmpi::gui::ModelOutcome& outcome);
    void busyChanged(bool busy);
    /// The loaded models or the active one changed.
    void modelsChanged();

private:
    struct Impl;
    void deliver(ModelOutcome outcome);
    void setBusy(bool busy);
    QString applyPrecision(tofmpi::CorrectionModel& model, const QString& path) const;
    std::unique_ptr<Impl> d_;
    bool busy_ = false;
    bool bf16_ = false;
};

} // namespace tofmpi::gui
