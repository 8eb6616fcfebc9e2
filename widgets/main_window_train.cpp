// MainWindow: Model > Train on accepted frames... (train_dialog.h) and Model > Fast inference.
#include "main_window.h"

#include "model_runner.h"
#include "train_dialog.h"

#include <QAction>
#include <QDateTime>
#include <algorithm>
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>

namespace tofmpi::gui {

namespace {

/// RECORDING_DIR/RECORDING_BASE.YYYYMMDD-HHMM.model, numbered when taken (its dataset too).
QString proposedModelPath(const QString& recording)
{
    const QFileInfo info(recording);
    const QString stem = QDir(info.absolutePath())
                             .filePath(info.completeBaseName() + QLatin1Char('.') +
                                       QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmm")));
    QString path = stem + QStringLiteral(".model");
    for (int n = 2; QFileInfo::exists(path) || QFileInfo::exists(path + QStringLiteral(".dataset")); ++n)
        path = stem + QStringLiteral("-%1.model").arg(n);
    return path;
}

} // namespace

bool MainWindow::trainingRunning() const { return trainDialog_ && trainDialog_->job()->running(); }

void MainWindow::showTrainDialog()
{
    if (!recording_)
        return;
    if (!trainDialog_) {
        trainDialog_ = new TrainDialog(this);
        connect(trainDialog_, &TrainDialog::aboutToTrain, this, &MainWindow::saveProjectNow);
        connect(trainDialog_, &TrainDialog::modelReady, this, [this](const QString& path) { loadModel(path); });
    }
    if (!trainDialog_->job()->running()) {
        const bool hasAb = std::find(recording_->info().planes.begin(), recording_->info().planes.end(), "ab") !=
                           recording_->info().planes.end();
        trainDialog_->setProject(project_ ? QString::fromStdString(project_->path()) : QString(),
                                 project_ ? project_->counts().accepted : 0, hasAb, options_, proposedModelPath(path_));
    }
    trainDialog_->show();
    trainDialog_->raise();
    trainDialog_->activateWindow();
}

void MainWindow::setFastInference(bool bf16)
{
    QSettings().setValue(QStringLiteral("model/fastInference"), bf16);
    if (fastModelAction_ && fastModelAction_->isChecked() != bf16) {
        const QSignalBlocker block(fastModelAction_);
        fastModelAction_->setChecked(bf16);
    }
    const QString kept = model_->setFastInference(bf16);
    modelCache_.clear(); // computed in the other precision
    if (!model_->hasModel())
        return;
    clearCorrected();
    requestModel();
    if (!kept.isEmpty())
        showNotice(kept);
    else
        statusBar()->showMessage(bf16 ? tr("Models run in bfloat16") : tr("Models run in float"), 4000);
}

} // namespace tofmpi::gui
