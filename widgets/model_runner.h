#pragma once
/// @file model_runner.h
/// Runs a correction model (tofmpi::CorrectionModel: a tofmpi model file or TorchScript) on
/// frames on a worker thread for the studio. The latest request wins: a waiting request is
/// replaced, and the outcome of a run that a newer request made stale is dropped (a forward
/// pass itself cannot be interrupted). libtorch stays out of this header.

#include "io/frame.h"

#include <QObject>
#include <QString>

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <memory>

namespace tofmpi::gui {

struct ModelOutcome {
    std::uint64_t id = 0;
    int frameIndex = -1;
    QString modelPath;
    cv::Mat corrected; ///< CV_32FC1 mm (0 where the input was invalid); empty on error
    double ms = 0;     ///< inference time
    QString error;
};

class ModelRunner : public QObject {
    Q_OBJECT
public:
    explicit ModelRunner(QObject* parent = nullptr);
    ~ModelRunner() override;

    /// Loads a model (replacing the current one); false with the message (naming the file) in
    /// *error when it cannot be loaded. `threads`: libtorch's CPU threads.
    bool load(const QString& path, QString* error, int threads = 2);
    void unload();
    bool hasModel() const;
    QString modelPath() const;
    /// "resnet18 FPN (tofmpi model)", "TorchScript".
    QString description() const;

    std::uint64_t request(int frameIndex, std::shared_ptr<const tofmpi::Frame> frame);
    /// Runs the model now on the calling thread (waits for a run in progress); throws
    /// tofmpi::Error. For batch work such as the histograms.
    cv::Mat correctNow(const tofmpi::Frame& frame);
    void cancelAll();
    bool busy() const { return busy_; }

Q_SIGNALS:
    void finished(const tofmpi::gui::ModelOutcome& outcome);
    void busyChanged(bool busy);

private:
    struct Impl;
    void deliver(ModelOutcome outcome);
    void setBusy(bool busy);
    std::unique_ptr<Impl> d_;
    bool busy_ = false;
};

} // namespace tofmpi::gui
