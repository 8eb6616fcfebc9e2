// MainWindow: triage of a whole recording - the quality scan that fills the frame table (on a
// background worker, cached in the review project), and Apply to pending of a rule.

#include "main_window.h"

#include "filmstrip.h"
#include "frame_browser.h"
#include "model_runner.h"
#include "model_scanner.h"
#include "overview_chart.h"
#include "quality_scanner.h"

#include "batch/accept_rule.h"
#include "review/model_scan.h"

#include <QFileInfo>

#include <QDockWidget>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

namespace tofmpi::gui {

void MainWindow::setupTriage()
{
    overview_ = new OverviewChart(this);
    auto* dock = new QDockWidget(tr("Recording overview"), this);
    dock->setObjectName(QStringLiteral("overviewDock"));
    dock->setWidget(overview_);
    addDockWidget(Qt::BottomDockWidgetArea, dock);
    connect(browser_, &FrameBrowser::projectChanged, overview_, &OverviewChart::setProject);
    connect(browser_, &FrameBrowser::refreshed, overview_, &OverviewChart::refresh);
    connect(browser_, &FrameBrowser::currentFrameChanged, overview_, &OverviewChart::setCurrentFrame);
    connect(overview_, &OverviewChart::frameActivated, this, &MainWindow::showFrame);
    connect(overview_, &OverviewChart::rangeSelected, browser_, &FrameBrowser::setRange);
    connect(browser_, &FrameBrowser::refreshed, filmstrip_, qOverload<>(&QWidget::update));
    connect(browser_, &FrameBrowser::currentFrameChanged, filmstrip_, &Filmstrip::setCurrentFrame);
    connect(filmstrip_, &Filmstrip::frameActivated, this, &MainWindow::showFrame);

    scanner_ = new QualityScanner(this);
    scanTimer_ = new QTimer(this);
    scanTimer_->setSingleShot(true);
    scanTimer_->setInterval(800);
    browserTimer_ = new QTimer(this);
    browserTimer_->setSingleShot(true);
    browserTimer_->setInterval(250);
    connect(scanTimer_, &QTimer::timeout, this, [this] {
        startQualityScan();
        startModelScan();
    });
    connect(browserTimer_, &QTimer::timeout, this, [this] { browser_->refresh(); });
    connect(scanner_, &QualityScanner::frameScanned, this, &MainWindow::onFrameScanned);
    connect(scanner_, &QualityScanner::progress, this,
            [this](int done, int total) { browser_->setScanProgress(done, total, scanner_->running()); });
    connect(scanner_, &QualityScanner::finished, this, [this](const tofmpi::QualityScanReport& r) {
        browser_->setScanProgress(scanner_->done(), scanner_->total(), false);
        browserTimer_->stop();
        browser_->refresh();
        saveProjectNow();
        statusBar()->showMessage(tr("Quality of %1 frames made in %2 s (%3 without a ground truth)")
                                     .arg(r.computed + r.failed)
                                     .arg(r.seconds, 0, 'f', 1)
                                     .arg(r.failed),
                                 6000);
    });
    connect(scanner_, &QualityScanner::runningChanged, this, [this](bool running) {
        browser_->setScanProgress(scanner_->done(), scanner_->total(), running);
    });
    connect(browser_, &FrameBrowser::scanRequested, this, [this] { startQualityScan(); });
    connect(browser_, &FrameBrowser::scanCancelRequested, this, &MainWindow::cancelQualityScan);
    connect(browser_, &FrameBrowser::applyRuleRequested, this,
            [this](const QString& rule, tofmpi::FrameStatus status) { applyRuleToPending(rule, status); });

    modelScanner_ = new ModelScanner(this);
    connect(model_, &ModelRunner::modelsChanged, this, &MainWindow::updateModelColumn);
    connect(modelScanner_, &ModelScanner::frameMeasured, this, &MainWindow::onModelMeasured);
    connect(modelScanner_, &ModelScanner::progress, this,
            [this](int done, int total) { browser_->setModelScanProgress(done, total, modelScanner_->running()); });
    connect(modelScanner_, &ModelScanner::runningChanged, this, [this](bool running) {
        browser_->setModelScanProgress(modelScanner_->done(), modelScanner_->total(), running);
    });
    connect(modelScanner_, &ModelScanner::finished, this, [this](const tofmpi::ModelScanReport& r) {
        browserTimer_->stop();
        browser_->refresh();
        saveProjectNow();
        if (!r.error.empty()) {
            setStatusWarning(tr("The model was not measured: %1").arg(QString::fromStdString(r.error)));
            return;
        }
        statusBar()->showMessage(tr("Model measured on %1 frames in %2 s (%3 without a result)")
                                     .arg(r.measured + r.failed)
                                     .arg(r.seconds, 0, 'f', 1)
                                     .arg(r.failed),
                                 6000);
    });
    connect(browser_, &FrameBrowser::modelScanCancelRequested, this, &MainWindow::cancelModelScan);
}

void MainWindow::updateModelColumn()
{
    // The key names the file's contents as loaded and the precision: a model loaded again after
    // its file changed, or switched to bfloat16, has another key, and is measured again.
    const std::string key = model_->modelKey();
    if (key == modelKey_)
        return;
    modelKey_ = key;
    modelScanner_->cancel();
    browser_->setModelScanProgress(0, 0, false);
    browser_->setModelColumn(key, key.empty() ? QString() : QFileInfo(model_->modelPath()).fileName());
    overview_->setModelKey(key);
    if (autoScan_)
        startModelScan();
}

void MainWindow::startModelScan(bool all)
{
    if (!project_ || !recording_ || modelKey_.empty() || !model_->hasModel() ||
        project_->frameCount() > recording_->frameCount() || !project_->recordingCheck().matches) {
        modelScanner_->cancel();
        return;
    }
    std::vector<tofmpi::QualityScanItem> items = tofmpi::modelScanItems(*project_, modelKey_, all);
    if (items.empty()) {
        modelScanner_->cancel();
        browser_->setModelScanProgress(0, 0, false);
        return;
    }
    modelScanner_->start(recording_, std::move(items), model_->backgroundCorrector(), modelKey_);
}

void MainWindow::cancelModelScan()
{
    modelScanner_->cancel();
    browser_->setModelScanProgress(0, 0, false);
    browser_->refresh();
    saveProjectNow();
}

void MainWindow::onModelMeasured(int frame, const tofmpi::ModelError& error)
{
    // Kept only for the model shown and while the frame has the parameters it was measured with.
    if (!reviewed(frame) || error.model != modelKey_ || error.paramsHash != project_->paramsFingerprintFor(frame))
        return;
    project_->setModelError(frame, error);
    scheduleProjectSave();
    if (!browserTimer_->isActive())
        browserTimer_->start();
}

void MainWindow::startQualityScan(bool all)
{
    scanTimer_->stop();
    if (!project_ || !recording_ || project_->frameCount() > recording_->frameCount() ||
        !project_->recordingCheck().matches) {
        scanner_->cancel();
        return; // no project, or one whose recording changed: its summaries would not be its frames'
    }
    std::vector<tofmpi::QualityScanItem> items = tofmpi::qualityScanItems(*project_, all);
    if (items.empty()) {
        scanner_->cancel();
        browser_->setScanProgress(0, 0, false);
        return;
    }
    scanner_->start(recording_, std::move(items), 2);
}

void MainWindow::cancelQualityScan()
{
    scanTimer_->stop();
    scanner_->cancel();
    browser_->setScanProgress(scanner_->done(), scanner_->total(), false);
    browser_->refresh();
    saveProjectNow();
}

void MainWindow::scheduleQualityScan()
{
    if (autoScan_ && project_)
        scanTimer_->start();
}

void MainWindow::onFrameScanned(int frame, const tofmpi::ResultSummary& summary)
{
    // Kept only when the frame still has the parameters it was computed with.
    if (!reviewed(frame) || summary.paramsHash != project_->paramsFingerprintFor(frame))
        return;
    project_->setSummary(frame, summary);
    scheduleProjectSave();
    if (!browserTimer_->isActive())
        browserTimer_->start();
}

bool MainWindow::applyStatuses(const std::vector<int>& frames, tofmpi::FrameStatus status,
                               const std::string& action, const std::string& note)
{
    if (!project_)
        return false;
    try {
        project_->setStatuses(frames, status, action, note);
    } catch (const std::exception& e) {
        const QString message = tr("The decisions were not saved: %1").arg(QString::fromStdString(e.what()));
        showNotice(message);
        setStatusWarning(message);
        return false;
    }
    browser_->refresh();
    statusBar()->showMessage(tr("%n frame(s): %1 (saved)", nullptr, int(frames.size())).arg(actionText(action)), 4000);
    updateControls();
    Q_EMIT projectSaved();
    return true;
}

int MainWindow::applyRuleToPending(const QString& text, tofmpi::FrameStatus status, bool confirm)
{
    if (!project_ || status == tofmpi::FrameStatus::Pending)
        return 0;
    std::optional<tofmpi::AcceptRule> rule;
    try {
        rule = tofmpi::parseAcceptRule(text.trimmed().toStdString());
    } catch (const std::exception& e) {
        showNotice(tr("Rule not applied: %1").arg(QString::fromStdString(e.what())));
        return 0;
    }
    std::vector<int> frames;
    std::vector<tofmpi::FrameStatus> before;
    for (const tofmpi::FrameReview& f : project_->frames())
        if (f.status == tofmpi::FrameStatus::Pending && rule->acceptsFrame(*project_, f.index, nullptr, modelKey_)) {
            frames.push_back(f.index);
            before.push_back(f.status);
        }
    if (frames.empty()) {
        showNotice(tr("No pending frame matches %1.").arg(text.trimmed()));
        return 0;
    }
    const QString verb = status == tofmpi::FrameStatus::Accepted   ? tr("Accept")
                         : status == tofmpi::FrameStatus::Rejected ? tr("Reject")
                                                                   : tr("Flag");
    if (confirm) {
        const auto answer = QMessageBox::question(
            this, tr("Apply to pending frames"),
            tr("%1 %n pending frame(s) matching\n%2\n?", nullptr, int(frames.size())).arg(verb, text.trimmed()),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer != QMessageBox::Yes)
            return 0;
    }
    const std::string action = "rule:" + tofmpi::decisionVerb(status);
    const std::string note = "rule: " + rule->text;
    if (!applyStatuses(frames, status, action, note))
        return 0;
    const int n = int(frames.size());
    undo_->push(new StatusesCommand(this, std::move(frames), std::move(before), status, action, note,
                                    tr("%1 %n pending frame(s) by rule", nullptr, n).arg(verb)));
    return n;
}

} // namespace tofmpi::gui
