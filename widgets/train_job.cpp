#include "train_job.h"

#include "batch/export_dataset.h"
#include "common/cancel.h"
#include "common/error.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPointer>
#include <QThread>

#include <signal.h>
#include <sys/types.h>

namespace tofmpi::gui {

QStringList TrainJobParams::trainArguments() const
{
    QStringList a{QStringLiteral("train"), QStringLiteral("--dataset"), datasetDir()};
    if (quick)
        a << QStringLiteral("--preset") << QStringLiteral("quick");
    if (epochs > 0)
        a << QStringLiteral("--epochs") << QString::number(epochs);
    a << QStringLiteral("--max-minutes") << QString::number(maxMinutes);
    if (input != QLatin1String("depth"))
        a << QStringLiteral("--input") << input;
    if (synthetic > 0)
        a << QStringLiteral("--synthetic") << QString::number(synthetic) << QStringLiteral("--mpi-model") << mpiModel;
    a << QStringLiteral("--threads") << QString::number(threads) << QStringLiteral("--out") << model;
    return a;
}

QString TrainJobParams::datasetDir() const { return model + QStringLiteral(".dataset"); }

TrainJob::TrainJob(QObject* parent) : QObject(parent) {}

TrainJob::~TrainJob()
{
    if (cancelExport_)
        *cancelExport_ = true;
    if (exporter_) {
        exporter_->wait();
        delete exporter_;
    }
    if (process_ && process_->state() != QProcess::NotRunning) {
        process_->terminate(); // the weights so far go to MODEL.ckpt
        if (!process_->waitForFinished(15000)) {
            process_->kill();
            process_->waitForFinished(3000);
        }
    }
}

bool TrainJob::start(const TrainJobParams& params, QString* error)
{
    const auto refuse = [error](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    if (running())
        return refuse(tr("A training run is in progress."));
    if (params.project.isEmpty() || !QFileInfo::exists(params.project))
        return refuse(tr("The review project %1 does not exist (review some frames first).").arg(params.project));
    if (params.model.isEmpty())
        return refuse(tr("No model file was given."));
    if (QFileInfo::exists(params.datasetDir()))
        return refuse(tr("%1 exists: choose another model name, or remove it.").arg(params.datasetDir()));
    params_ = params;
    if (params_.program.isEmpty())
        params_.program = QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("tofmpi"));
    log_.clear();
    pending_.clear();
    epochsDone_ = 0;
    cancelRequested_ = false;
    signalsReady_ = false;
    stage_ = Stage::Export;

    tofmpi::ExportDatasetParams ep;
    ep.projects = {params_.project.toStdString()};
    ep.outDir = params_.datasetDir().toStdString();
    ep.jobs = std::max(1, params_.threads);
    ep.open = params_.open;
    cancelExport_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancelFlag = cancelExport_;
    QPointer<TrainJob> self(this);
    exporter_ = QThread::create([this, self, ep, cancelFlag] {
        int ok = 0, failedFrames = 0;
        QString message;
        bool wasCancelled = false;
        try {
            const tofmpi::BatchSummary s = tofmpi::exportDataset(
                ep,
                [this, self](const tofmpi::BatchProgress& p) {
                    TrainJobProgress pr;
                    pr.stage = QStringLiteral("export");
                    pr.done = p.done;
                    pr.total = p.total;
                    pr.elapsedS = p.elapsedS;
                    QMetaObject::invokeMethod(this, [self, pr] {
                        if (self)
                            Q_EMIT self->progress(pr);
                    }, Qt::QueuedConnection);
                },
                {}, [cancelFlag] { return cancelFlag->load(); });
            ok = s.ok;
            failedFrames = s.failed;
        } catch (const tofmpi::Cancelled&) {
            wasCancelled = true;
        } catch (const std::exception& e) {
            message = QString::fromStdString(e.what());
        }
        QMetaObject::invokeMethod(this, [self, ok, failedFrames, message, wasCancelled] {
            if (self)
                self->exportDone(ok, failedFrames, message, wasCancelled);
        }, Qt::QueuedConnection);
    });
    exporter_->start();
    return true;
}

void TrainJob::exportDone(int ok, int failedFrames, const QString& error, bool wasCancelled)
{
    if (exporter_) {
        exporter_->wait();
        delete exporter_;
        exporter_ = nullptr;
    }
    // start() refused an existing dataset folder: this one is the run's own.
    const auto dropDataset = [this] { QDir(params_.datasetDir()).removeRecursively(); };
    if (wasCancelled || cancelRequested_) {
        dropDataset();
        end();
        Q_EMIT cancelled(tr("Cancelled while exporting the accepted frames: nothing was trained."));
        return;
    }
    if (!error.isEmpty() || ok == 0) {
        dropDataset();
        end();
        Q_EMIT failed(error.isEmpty() ? tr("No accepted frame could be exported (%1 failed).").arg(failedFrames)
                                      : tr("Exporting the accepted frames failed: %1").arg(error));
        return;
    }
    if (failedFrames > 0)
        log_ += tr("%1 accepted frames could not be exported and are left out (see %2/manifest.json).\n")
                    .arg(failedFrames)
                    .arg(params_.datasetDir());
    startTraining();
}

void TrainJob::startTraining()
{
    stage_ = Stage::Train;
    process_ = new QProcess(this);
    connect(process_, &QProcess::readyReadStandardOutput, this, &TrainJob::readOutput);
    connect(process_, &QProcess::readyReadStandardError, this,
            [this] { log_ += QString::fromLocal8Bit(process_->readAllStandardError()); });
    connect(process_, &QProcess::finished, this, &TrainJob::processFinished);
    connect(process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
        if (e == QProcess::FailedToStart) {
            const QString why = process_->errorString();
            process_->deleteLater();
            process_ = nullptr;
            end();
            Q_EMIT failed(tr("%1 could not be started: %2").arg(params_.program, why));
        }
    });
    process_->start(params_.program, params_.trainArguments() << QStringLiteral("--progress-json"));
}

void TrainJob::readOutput()
{
    pending_ += process_->readAllStandardOutput();
    for (;;) {
        const int nl = pending_.indexOf('\n');
        if (nl < 0)
            break;
        const QJsonObject o = QJsonDocument::fromJson(pending_.left(nl)).object();
        pending_.remove(0, nl + 1);
        const QString event = o.value(QLatin1String("event")).toString();
        if (!event.isEmpty())
            signalsReady_ = true; // train's signal handlers are in place before its first event
        TrainJobProgress p;
        if (event == QLatin1String("data")) {
            p.stage = QStringLiteral("data");
            p.done = o.value(QLatin1String("done")).toInt();
            p.total = o.value(QLatin1String("total")).toInt();
            p.elapsedS = o.value(QLatin1String("elapsed_s")).toDouble();
            Q_EMIT progress(p);
        } else if (event == QLatin1String("step")) {
            p.stage = QStringLiteral("train");
            p.epoch = o.value(QLatin1String("epoch")).toInt();
            p.epochs = o.value(QLatin1String("epochs")).toInt();
            p.step = o.value(QLatin1String("step")).toInt();
            p.steps = o.value(QLatin1String("steps")).toInt();
            p.loss = o.value(QLatin1String("loss")).toDouble();
            p.elapsedS = o.value(QLatin1String("elapsed_s")).toDouble();
            p.remainingS = o.value(QLatin1String("remaining_s")).toDouble();
            Q_EMIT progress(p);
        } else if (event == QLatin1String("epoch")) {
            epochsDone_ = o.value(QLatin1String("epoch")).toInt();
            Q_EMIT epochFinished(epochsDone_, o.value(QLatin1String("train_loss")).toDouble(),
                                 o.value(QLatin1String("validation_loss")).toDouble());
        } else if (event == QLatin1String("done")) {
            epochsDone_ = o.value(QLatin1String("epochs_done")).toInt();
        }
    }
}

void TrainJob::processFinished(int exitCode, QProcess::ExitStatus status)
{
    readOutput();
    log_ += QString::fromLocal8Bit(process_->readAllStandardError());
    process_->deleteLater();
    process_ = nullptr;
    end();
    if (status == QProcess::NormalExit && exitCode == 0 && QFileInfo::exists(params_.model)) {
        Q_EMIT finished(params_.model, epochsDone_);
    } else if ((status == QProcess::NormalExit && exitCode == tofmpi::kExitCancelled) ||
               (cancelRequested_ && status == QProcess::CrashExit)) { // SIGTERM before train's handlers
        Q_EMIT cancelled(QFileInfo::exists(params_.model + QStringLiteral(".ckpt"))
                             ? tr("Cancelled after %1 epochs: no model was written; the weights so far are in %2.ckpt "
                                  "(tofmpi train --resume goes on from them).")
                                   .arg(epochsDone_)
                                   .arg(params_.model)
                             : tr("Cancelled: no model was written."));
    } else {
        QString tail = log_.trimmed();
        const int cut = tail.lastIndexOf(QLatin1String("error:"));
        if (cut >= 0)
            tail = tail.mid(cut);
        Q_EMIT failed(status == QProcess::CrashExit ? tr("Training crashed: %1").arg(tail)
                                                    : tr("Training failed (exit %1): %2").arg(exitCode).arg(tail));
    }
}

void TrainJob::cancel()
{
    cancelRequested_ = true;
    if (stage_ == Stage::Export && cancelExport_)
        *cancelExport_ = true;
    else if (stage_ == Stage::Train && process_)
        process_->terminate();
}

bool TrainJob::stopAndKeep()
{
    if (stage_ != Stage::Train || !process_ || !signalsReady_ || process_->processId() <= 0)
        return false;
    return ::kill(pid_t(process_->processId()), SIGUSR1) == 0;
}

void TrainJob::end()
{
    stage_ = Stage::Idle;
    cancelExport_.reset();
}

} // namespace tofmpi::gui
