// MainWindow: Model > Train on accepted frames... (train_dialog.h), Compare with another model and
// Fast inference.
#include "main_window.h"

#include "model_runner.h"
#include "train_dialog.h"
#include "view_panels.h"

#include <QAction>
#include <QDateTime>
#include <algorithm>
#include <QDir>
#include <QFileInfo>
#include <QInputDialog>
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

bool MainWindow::setCompareModel(const QString& path)
{
    if (!path.isEmpty() && (!model_->modelPaths().contains(path) || path == model_->modelPath()))
        return false;
    if (path == comparePath_)
        return true;
    comparePath_ = path;
    compared_ = cv::Mat();
    depthPanel_->clearCompared();
    cloudPanel_->clearCompared();
    const bool on = !path.isEmpty();
    model_->cancelAll(); // a run for the old comparison; requested again below
    depthPanel_->setCompareMode(on, QFileInfo(model_->modelPath()).fileName(), QFileInfo(path).fileName());
    cloudPanel_->setCompareVisible(on);
    if (on)
        cloudPanel_->setCaptions(tr("A: %1").arg(QFileInfo(model_->modelPath()).fileName()),
                                 tr("B: %1").arg(QFileInfo(path).fileName()));
    if (on)
        statusBar()->showMessage(tr("Comparing %1 (A) with %2 (B)")
                                     .arg(QFileInfo(model_->modelPath()).fileName(), QFileInfo(path).fileName()),
                                 5000);
    requestModel(); // A from the cache when it ran (then correctedShown), B when comparing
    return true;
}

void MainWindow::chooseCompareModel()
{
    if (!comparePath_.isEmpty()) { // the action ends a comparison in progress
        setCompareModel(QString());
        return;
    }
    QStringList others;
    for (const QString& p : model_->modelPaths())
        if (p != model_->modelPath())
            others << p;
    if (others.isEmpty()) {
        showNotice(tr("Load a second model to compare with (Model > Load model): the active one is A, the other B"));
        return;
    }
    QString b = others.back();
    if (others.size() > 1) {
        bool ok = false;
        b = QInputDialog::getItem(this, tr("Compare with"),
                                  tr("Model B (A is the active model, %1):").arg(QFileInfo(model_->modelPath()).fileName()),
                                  others, others.size() - 1, false, &ok);
        if (!ok)
            return;
    }
    setCompareModel(b);
}

} // namespace tofmpi::gui
