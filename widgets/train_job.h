#pragma once
/// @file train_job.h
/// Model > Train on accepted frames...: the studio's training run, in two stages.
///  1. The project's accepted frames are exported as a dataset (tofmpi::exportDataset, on a
///     worker thread, with the options the studio opened the recording with) to MODEL.dataset/.
///  2. `tofmpi train --dataset MODEL.dataset ... --progress-json` runs as a worker process
///     (libtorch's threads and memory stay out of the studio); its JSON lines become signals.
/// Cancel stops the export (nothing is kept) or the training (SIGTERM: the weights so far go to
/// MODEL.ckpt, no model is written); Stop and keep ends the training after its current epoch
/// (SIGUSR1) and writes the model.

#include "io/recording.h"

#include <QMetaType>
#include <QObject>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <atomic>
#include <memory>

class QThread;

namespace tofmpi::gui {

struct TrainJobParams {
    QString program;           ///< the tofmpi command (default: beside the studio)
    QString project;           ///< the review project whose accepted frames are trained on
    tofmpi::OpenOptions open;  ///< how the recording is opened (as the studio opened it)
    QString model;             ///< the model to write; the dataset goes to MODEL.dataset/
    bool quick = true;         ///< train --preset quick (the options below override it)
    int epochs = 0;            ///< 0: the preset's (90) or train's default
    double maxMinutes = 10;    ///< 0: no time limit
    QString input = QStringLiteral("depth"); ///< depth or depth+ab
    int synthetic = 0;         ///< synthetic frames added to the training set
    QString mpiModel = QStringLiteral("physical"); ///< their multipath
    int threads = 2;
    /// train's arguments after `tofmpi` (shown in the dialog, so that it can be rerun headless).
    QStringList trainArguments() const;
    /// MODEL.dataset
    QString datasetDir() const;
};

/// A training step or a stage change, for the progress display.
struct TrainJobProgress {
    QString stage;             ///< "export", "data" (reading the frames), "train"
    int done = 0, total = 0;   ///< export / data: frames
    int epoch = 0, epochs = 0, step = 0, steps = 0;
    double loss = 0, elapsedS = 0, remainingS = 0;
};

class TrainJob : public QObject {
    Q_OBJECT
public:
    explicit TrainJob(QObject* parent = nullptr);
    /// Cancels a run still going and waits for it (up to a few seconds for the process).
    ~TrainJob() override;

    /// Starts a run; false (with the reason in *error) when one is running or the parameters
    /// are unusable (no project, no model path, an output that exists).
    bool start(const TrainJobParams& params, QString* error = nullptr);
    bool running() const { return stage_ != Stage::Idle; }
    /// Cancels: see the file comment. `cancelled` follows.
    void cancel();
    /// During training: ends after the current epoch and writes the model (`finished` follows).
    /// False when the training has not started yet (nothing to keep).
    bool stopAndKeep();
    /// The process's standard error so far (train's own messages).
    QString processLog() const { return log_; }

Q_SIGNALS:
    void progress(const tofmpi::gui::TrainJobProgress& progress);
    void epochFinished(int epoch, double trainLoss, double validationLoss);
    /// The model was written (its path), after `epochs` epochs.
    void finished(const QString& model, int epochs);
    void failed(const QString& message);
    void cancelled(const QString& message);

private:
    enum class Stage { Idle, Export, Train };
    void exportDone(int ok, int failed, const QString& error, bool wasCancelled);
    void startTraining();
    void readOutput();
    void processFinished(int exitCode, QProcess::ExitStatus status);
    void end();

    Stage stage_ = Stage::Idle;
    TrainJobParams params_;
    QThread* exporter_ = nullptr;
    std::shared_ptr<std::atomic<bool>> cancelExport_;
    QProcess* process_ = nullptr;
    QByteArray pending_;
    QString log_;
    int epochsDone_ = 0;
    bool cancelRequested_ = false;
    bool signalsReady_ = false;
};

} // namespace tofmpi::gui

Q_DECLARE_METATYPE(tofmpi::gui::TrainJobProgress)
