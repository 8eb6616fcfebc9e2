// MainWindow: the review itself - showing a frame, the live ground-truth preview on the worker
// thread, decisions and parameter edits through the undo stack into the review project.

#include "main_window.h"

#include "cloud_view.h"
#include "depth_view.h"
#include "frame_browser.h"
#include "gt_worker.h"
#include "model_bar.h"
#include "model_runner.h"
#include "parameter_panel.h"
#include "view_panels.h"

#include "common/error.h"
#include "groundtruth/recording_axis.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

#include <algorithm>
#include <exception>
#include <utility>

namespace tofmpi::gui {

namespace {
constexpr std::size_t kCacheSize = 8; // ~7 MB each (result images + display cloud)

QByteArray paramsKey(const tofmpi::GroundTruthParams& p)
{
    return QJsonDocument(tofmpi::paramsToJson(p)).toJson(QJsonDocument::Compact);
}

/// How long a step's ground truth waits at most for the views to draw the raw frame.
constexpr int kStepWaitMs = 250;

double msSince(std::chrono::steady_clock::time_point t)
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

void MainWindow::showFrame(int index)
{
    if (!recording_)
        return;
    index = std::clamp(index, 0, recording_->frameCount() - 1);
    if (index == current_ && frame_) {
        updateControls();
        return;
    }
    stepStart_ = std::chrono::steady_clock::now();
    stepDrawn_ = false;
    afterStep_ = nullptr;
    current_ = index;
    shownResult_.reset();
    updateControls();
    browser_->setCurrentFrame(index);
    if (project_ && index < project_->frameCount()) {
        project_->setCurrentFrame(index);
        scheduleProjectSave();
    }
    try {
        auto frame = std::make_shared<const tofmpi::Frame>(recording_->readFrame(index));
        depthPanel_->setRaw(frame->depth);
        try {
            const tofmpi::PointCloud cloud = tofmpi::frameCloud(*frame);
            cloudView()->setCloud(cloud, frame->camera.depthKind, depthView()->range());
        } catch (const std::exception& e) {
            cloudView()->clear();
            showNotice(tr("Frame %1: no 3D view: %2").arg(index).arg(QString::fromStdString(e.what())));
        }
        frame_ = std::move(frame);
        clearCorrected();
        if (model_->hasModel() && autoModelAction_->isChecked())
            requestModel();
        const bool reviewed = project_ && index < project_->frameCount();
        const tofmpi::GroundTruthParams params = reviewed ? project_->paramsFor(index) : previewParams_;
        paramPanel_->setParams(params, reviewed && project_->frame(index).params.has_value());
        requestPreview(params);
        stepDrawn_ = true;
        // Should no view draw (all hidden), what waits for the drawing runs anyway.
        QTimer::singleShot(kStepWaitMs, this, [this] {
            if (auto apply = takeAfterStep())
                apply();
        });
    } catch (const std::exception& e) {
        const QString message = QString::fromStdString(e.what());
        frame_.reset();
        worker_->cancelAll();
        depthPanel_->clear();
        cloudView()->clear();
        paramPanel_->clearResult();
        showNotice(message);
        setStatusWarning(message);
        stepStart_.reset();
    }
    updateStatus();
    Q_EMIT frameShown(index);
}

void MainWindow::requestPreview(const tofmpi::GroundTruthParams& params)
{
    // The result shown belongs to other parameters from now on: a decision made before the new
    // one arrives must not store its summary.
    if (shownResult_ && paramsKey(shownResult_->params) != paramsKey(params))
        shownResult_.reset();
    previewParams_ = params;
    previewStart_ = std::chrono::steady_clock::now();
    previewDrawn_ = false;
    if (!frame_)
        return;
    const QByteArray key = paramsKey(params);
    for (const CacheEntry& e : cache_)
        if (e.frame == current_ && e.params == key) {
            // A step shows the raw frame first: the cached ground truth follows once the views
            // have drawn it (onRendered), otherwise from the event loop.
            worker_->cancelAll();
            const int frame = current_;
            auto apply = [this, frame, key, result = e.result, display = e.display] {
                if (frame == current_ && key == paramsKey(previewParams_) && shownResult_ != result)
                    showResult(result, display);
            };
            if (stepStart_ && !stepDrawn_)
                afterStep_ = apply; // showFrame sets stepDrawn_ once the raw views are set
            else
                QTimer::singleShot(0, this, apply);
            return;
        }
    if (stepStart_ && !stepDrawn_) {
        // A step draws the raw frame first, then computes: the engine and the renderer do not
        // share the cores while the curator waits for the new frame.
        const int frame = current_;
        afterStep_ = [this, frame, key] {
            if (frame == current_ && frame_ && key == paramsKey(previewParams_))
                worker_->request(current_, frame_, previewParams_);
        };
        return;
    }
    worker_->request(current_, frame_, params);
}

void MainWindow::onWorkerFinished(const GtOutcome& outcome)
{
    if (outcome.result) {
        cache_.push_front({outcome.frameIndex, paramsKey(outcome.params), outcome.result, outcome.display});
        if (cache_.size() > kCacheSize)
            cache_.pop_back();
        // The summary of a frame's saved parameters is kept with it, even when the user has
        // moved on (a decision made before the result arrived).
        const int f = outcome.frameIndex;
        if (reviewed(f) && paramsKey(outcome.params) == paramsKey(project_->paramsFor(f))) {
            project_->setSummary(f, tofmpi::summarizeResult(*outcome.result));
            browser_->refresh(f);
            scheduleProjectSave();
        }
    }
    if (outcome.frameIndex != current_ || paramsKey(outcome.params) != paramsKey(previewParams_))
        return; // a frame or parameters no longer shown
    if (outcome.result)
        showResult(outcome.result, outcome.display);
    else
        showFailure(outcome.error);
}

void MainWindow::showResult(std::shared_ptr<const tofmpi::GroundTruthResult> result,
                            std::shared_ptr<const GtDisplay> display)
{
    shownResult_ = std::move(result);
    const tofmpi::GroundTruthResult& r = *shownResult_;
    depthPanel_->setResult(r);
    cloudView()->setMultipath(r.mpiBiasMm);
    cloudView()->setCorrection(r.correctionMm);
    try {
        if (display)
            cloudView()->setGroundTruth(display->cloud, display->labels, display->planes, display->axis);
        else
            cloudView()->clearGroundTruth();
    } catch (const std::exception& e) {
        cloudView()->clearGroundTruth();
        showNotice(tr("Frame %1: no ground-truth cloud: %2").arg(current_).arg(QString::fromStdString(e.what())));
    }
    const tofmpi::ResultSummary summary = tofmpi::summarizeResult(r);
    if (reviewed(current_) && paramsKey(r.params) == paramsKey(project_->paramsFor(current_))) {
        project_->setSummary(current_, summary);
        browser_->refresh(current_);
        scheduleProjectSave();
    }
    paramPanel_->setResult(summary, previewLatencyMs_);
    if (!r.warnings.empty()) {
        QStringList lines;
        for (const auto& w : r.warnings)
            lines << QString::fromStdString(w);
        statusBar()->showMessage(tr("Frame %1: %2").arg(current_).arg(lines.join(QStringLiteral("; "))), 8000);
    }
    previewDrawn_ = true;
    if (!cloudView()->groundTruthVisible()) {
        // The 3D view shows the raw cloud and does not render again: done once 2D is drawn.
        depthPanel_->rawView()->repaint();
        depthPanel_->rightView()->repaint();
        onRendered();
    }
}

void MainWindow::showFailure(const QString& message)
{
    shownResult_.reset();
    depthPanel_->clearResult();
    cloudView()->clearGroundTruth();
    const tofmpi::ResultSummary summary = tofmpi::failedSummary(message.toStdString());
    if (reviewed(current_) && paramsKey(previewParams_) == paramsKey(project_->paramsFor(current_))) {
        project_->setSummary(current_, summary);
        browser_->refresh(current_);
    }
    paramPanel_->setResult(summary, 0);
    previewDrawn_ = true;
}

std::function<void()> MainWindow::takeAfterStep()
{
    return std::exchange(afterStep_, nullptr);
}

void MainWindow::onRendered()
{
    if (stepStart_ && stepDrawn_) {
        stepLatencyMs_ = msSince(*stepStart_);
        stepStart_.reset();
        Q_EMIT stepShown(current_, stepLatencyMs_);
        if (auto apply = takeAfterStep())
            QTimer::singleShot(0, this, apply);
    }
    if (previewStart_ && previewDrawn_) {
        previewLatencyMs_ = msSince(*previewStart_);
        previewStart_.reset();
        if (shownResult_)
            paramPanel_->setResult(tofmpi::summarizeResult(*shownResult_), previewLatencyMs_);
        Q_EMIT groundTruthShown(current_, previewLatencyMs_);
    }
}

// ---- correction model --------------------------------------------------------------------

bool MainWindow::loadModel(const QString& path, QString* error)
{
    QString message;
    if (!model_->load(path, &message)) {
        showNotice(tr("Model not loaded: %1").arg(message));
        if (error)
            *error = message;
        return false;
    }
    // Results of an earlier load of the same file may be of other weights.
    const QString prefix = path + QLatin1Char('|');
    modelCache_.erase(std::remove_if(modelCache_.begin(), modelCache_.end(),
                                     [&](const ModelCacheEntry& e) { return e.key.startsWith(prefix); }),
                      modelCache_.end());
    statusBar()->showMessage(tr("Model %1 loaded (%2)").arg(QFileInfo(path).fileName(), model_->description()), 5000);
    if (!message.isEmpty()) // loaded, but in float although fast inference is on
        showNotice(message);
    if (depthPanel_->right() == DepthPanel::Right::GroundTruth || depthPanel_->right() == DepthPanel::Right::Difference)
        depthPanel_->setRight(DepthPanel::Right::Corrected);
    clearCorrected();
    requestModel();
    return true;
}

void MainWindow::chooseModel()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load correction model"), QString(),
                                                      tr("Models (*.model *.tofmpi *.pt *.pth *.ckpt);;All files (*)"));
    if (!path.isEmpty())
        loadModel(path);
}

void MainWindow::runModel()
{
    if (!model_->hasModel()) {
        chooseModel();
        return;
    }
    requestModel();
}

void MainWindow::showCorrected(const cv::Mat& corrected, const std::shared_ptr<const tofmpi::PointCloud>& cloud)
{
    corrected_ = corrected;
    depthPanel_->setCorrected(corrected);
    if (cloud && frame_)
        cloudPanel_->setCorrectedCloud(*cloud, frame_->camera.depthKind, depthView()->range());
    else
        cloudPanel_->clearCorrected();
}

void MainWindow::showCompared(const cv::Mat& corrected, const std::shared_ptr<const tofmpi::PointCloud>& cloud)
{
    compared_ = corrected;
    depthPanel_->setCompared(corrected);
    if (cloud && frame_)
        cloudPanel_->setComparedCloud(*cloud, frame_->camera.depthKind, depthView()->range());
    else
        cloudPanel_->clearCompared();
}

void MainWindow::clearCorrected()
{
    corrected_ = cv::Mat();
    compared_ = cv::Mat();
    depthPanel_->clearCorrected();
    depthPanel_->clearCompared();
    cloudPanel_->clearCorrected();
    cloudPanel_->clearCompared();
}

void MainWindow::requestModel()
{
    if (!frame_ || !model_->hasModel())
        return;
    auto cached = [this](const QString& path) -> const ModelCacheEntry* {
        const QString key = path + QLatin1Char('|') + QString::number(current_);
        for (const ModelCacheEntry& e : modelCache_)
            if (e.key == key)
                return &e;
        return nullptr;
    };
    const ModelCacheEntry* a = cached(model_->modelPath());
    const ModelCacheEntry* b = comparePath_.isEmpty() ? nullptr : cached(comparePath_);
    if (a)
        showCorrected(a->corrected, a->cloud);
    if (b)
        showCompared(b->corrected, b->cloud);
    if (a && (b || comparePath_.isEmpty())) {
        Q_EMIT correctedShown(current_, 0);
        return;
    }
    statusBar()->showMessage(tr("Running the model on frame %1...").arg(current_));
    // Only what is not cached: A (the active model), then B when comparing.
    model_->request(current_, frame_, comparePath_.isEmpty() || b ? QStringList() : QStringList{comparePath_}, !a);
}

void MainWindow::onModelFinished(const ModelOutcome& o)
{
    if (!o.error.isEmpty()) {
        showNotice(tr("Model: %1").arg(o.error));
        return;
    }
    modelCache_.push_front({o.modelPath + QLatin1Char('|') + QString::number(o.frameIndex), o.corrected, o.cloud});
    if (modelCache_.size() > 16)
        modelCache_.pop_back();
    if (o.frameIndex != current_)
        return;
    if (!comparePath_.isEmpty() && o.modelPath == comparePath_) {
        showCompared(o.corrected, o.cloud);
        if (o.last)
            Q_EMIT correctedShown(o.frameIndex, o.ms);
        return;
    }
    if (o.modelPath != model_->modelPath())
        return;
    showCorrected(o.corrected, o.cloud);
    const QString took = tr("%1 ms").arg(o.ms, 0, 'f', 0);
    modelBar_->setLastRun(took);
    statusBar()->showMessage(tr("Frame %1 corrected by %2 in %3").arg(o.frameIndex).arg(model_->description(), took), 5000);
    if (o.last)
        Q_EMIT correctedShown(o.frameIndex, o.ms);
}

// ---- decisions -----------------------------------------------------------------------------

void MainWindow::accept() { decide(tofmpi::FrameStatus::Accepted, {}, true); }
void MainWindow::reject() { decide(tofmpi::FrameStatus::Rejected, {}, true); }

void MainWindow::flag()
{
    if (!reviewed(current_))
        return;
    bool ok = false;
    const QString note = QInputDialog::getText(
        this, tr("Flag frame %1").arg(current_), tr("Note (optional):"), QLineEdit::Normal,
        QString::fromStdString(project_->frame(current_).note), &ok);
    if (ok)
        flagWithNote(note);
}

void MainWindow::flagWithNote(const QString& note) { decide(tofmpi::FrameStatus::Flagged, note, false); }

void MainWindow::editNote()
{
    if (!reviewed(current_))
        return;
    const tofmpi::FrameReview& f = project_->frame(current_);
    bool ok = false;
    const QString note = QInputDialog::getText(this, tr("Note of frame %1").arg(current_),
                                               tr("Note:"), QLineEdit::Normal,
                                               QString::fromStdString(f.note), &ok);
    if (!ok || note.toStdString() == f.note)
        return;
    const tofmpi::FrameStatus status = f.status;
    const std::string before = f.note;
    if (applyDecision(current_, status, note.toStdString(), "note"))
        undo_->push(new DecisionCommand(this, current_, status, before, status, note.toStdString(), "note"));
}

void MainWindow::decide(tofmpi::FrameStatus status, const QString& note, bool keepNote)
{
    if (!reviewed(current_)) {
        if (project_ && current_ >= 0)
            statusBar()->showMessage(tr("Frame %1 is not in the review project (%2 frames)")
                                         .arg(current_)
                                         .arg(project_->frameCount()),
                                     5000);
        return;
    }
    const tofmpi::FrameReview& f = project_->frame(current_);
    const std::string newNote = keepNote ? f.note : note.toStdString();
    const std::string action = status == tofmpi::FrameStatus::Accepted   ? "accept"
                               : status == tofmpi::FrameStatus::Rejected ? "reject"
                               : status == tofmpi::FrameStatus::Flagged  ? "flag"
                                                                         : "reset";
    const tofmpi::FrameStatus fromStatus = f.status;
    const std::string fromNote = f.note;
    const int decided = current_;
    // Saved first; only a saved decision goes on the undo stack (its redo history stays intact
    // when the save fails).
    if (!applyDecision(decided, status, newNote, action))
        return;
    undo_->push(new DecisionCommand(this, decided, fromStatus, fromNote, status, newNote, action));
    if (advanceAfterDecision() && decided < frameCount() - 1)
        showFrame(decided + 1);
}

bool MainWindow::applyDecision(int frame, tofmpi::FrameStatus status, const std::string& note,
                               const std::string& action)
{
    if (!project_)
        return false;
    try {
        std::optional<tofmpi::ResultSummary> summary;
        if (frame == current_ && shownResult_ &&
            paramsKey(shownResult_->params) == paramsKey(project_->paramsFor(frame)))
            summary = tofmpi::summarizeResult(*shownResult_);
        project_->setDecision(frame, status, note, summary ? &*summary : nullptr, action);
    } catch (const std::exception& e) {
        const QString message = tr("The decision was not saved: %1").arg(QString::fromStdString(e.what()));
        showNotice(message);
        setStatusWarning(message);
        return false;
    }
    browser_->refresh(frame);
    statusBar()->showMessage(tr("Frame %1: %2 (saved)").arg(frame).arg(actionText(action)), 3000);
    if (frame != current_)
        showFrame(frame); // undo / redo of another frame's decision: show it
    updateControls();
    Q_EMIT projectSaved();
    return true;
}

// ---- parameters ----------------------------------------------------------------------------

void MainWindow::pushParams(std::vector<int> frames, std::optional<tofmpi::GroundTruthParams> params,
                            const std::string& action, const QString& text)
{
    if (!project_)
        return;
    frames.erase(std::remove_if(frames.begin(), frames.end(), [this](int f) { return !reviewed(f); }),
                 frames.end());
    if (frames.empty())
        return;
    std::vector<std::optional<tofmpi::GroundTruthParams>> before;
    bool changes = false;
    // A change is a different effective parameter set, or going back to the defaults.
    for (int f : frames) {
        const auto& own = project_->frame(f).params;
        before.push_back(own);
        changes = changes || (params ? paramsKey(*params) != paramsKey(project_->paramsFor(f)) : own.has_value());
    }
    if (!changes)
        return;
    if (params) {
        try {
            params->validate();
        } catch (const std::exception& e) {
            showNotice(tr("Parameters not applied: %1").arg(QString::fromStdString(e.what())));
            return;
        }
    }
    const int focus = current_;
    if (!applyParams(frames, params, action, focus))
        return;
    undo_->push(new ParamsCommand(this, std::move(frames), std::move(before), std::move(params), action, focus, text));
}

bool MainWindow::applyParams(const std::vector<int>& frames,
                             const std::optional<tofmpi::GroundTruthParams>& params,
                             const std::string& action, int focus)
{
    if (!project_)
        return false;
    try {
        project_->setParams(frames, params, action);
    } catch (const std::exception& e) {
        const QString message = tr("The parameters were not saved: %1").arg(QString::fromStdString(e.what()));
        showNotice(message);
        setStatusWarning(message);
        return false;
    }
    for (int f : frames)
        browser_->refresh(f);
    scheduleQualityScan(); // their summaries were made with the parameters before
    if (std::find(frames.begin(), frames.end(), current_) != frames.end()) {
        const tofmpi::GroundTruthParams p = project_->paramsFor(current_);
        paramPanel_->setParams(p, project_->frame(current_).params.has_value());
        if (paramsKey(p) != paramsKey(previewParams_))
            requestPreview(p);
    } else if (focus >= 0 && focus != current_) {
        showFrame(focus); // undo / redo of an edit made on another frame: show that frame
    }
    Q_EMIT projectSaved();
    return true;
}

void MainWindow::copyFromPrevious()
{
    if (!reviewed(current_) || current_ == 0)
        return;
    pushParams({current_}, project_->frame(current_ - 1).params, "copy-previous",
               tr("Copy the parameters of frame %1 to frame %2").arg(current_ - 1).arg(current_));
}

void MainWindow::applyToFollowing()
{
    if (!reviewed(current_))
        return;
    std::vector<int> frames{current_};
    int kept = 0;
    for (int f = current_ + 1; f < project_->frameCount(); ++f) {
        if (project_->frame(f).status == tofmpi::FrameStatus::Pending)
            frames.push_back(f);
        else
            ++kept;
    }
    pushParams(frames, paramPanel_->params(), "apply-following",
               tr("Apply the parameters of frame %1 to %2 following frames").arg(current_).arg(frames.size() - 1));
    statusBar()->showMessage(tr("Parameters applied to %1 following pending frames; %2 decided frames kept")
                                 .arg(frames.size() - 1)
                                 .arg(kept),
                             6000);
}

void MainWindow::resetToDefaults()
{
    if (!reviewed(current_))
        return;
    pushParams({current_}, std::nullopt, "params-cleared",
               tr("Use the default parameters for frame %1").arg(current_));
}

void MainWindow::makeDefaults()
{
    if (!project_)
        return;
    const tofmpi::GroundTruthParams p = paramPanel_->params();
    try {
        p.validate();
    } catch (const std::exception& e) {
        showNotice(tr("Parameters not applied: %1").arg(QString::fromStdString(e.what())));
        return;
    }
    if (paramsKey(p) == paramsKey(project_->defaults()))
        return;
    const tofmpi::GroundTruthParams before = project_->defaults();
    if (applyDefaults(p))
        undo_->push(new DefaultsCommand(this, before, p, tr("Change the project's defaults")));
}

void MainWindow::useRecordingAxis()
{
    if (!recording_)
        return;
    if (!paramPanel_->recordingAxis()) {
        tofmpi::RecordingAxis axis;
        try {
            QGuiApplication::setOverrideCursor(Qt::WaitCursor);
            statusBar()->showMessage(tr("Estimating the recording's floor axis from up to 24 of its frames\u2026"));
            statusBar()->repaint();
            tofmpi::RecordingAxisParams rp;
            rp.minSupport = std::size_t(std::max(3, paramPanel_->params().minInliers));
            axis = tofmpi::estimateRecordingAxis(*recording_, rp);
            QGuiApplication::restoreOverrideCursor();
        } catch (const std::exception& e) {
            QGuiApplication::restoreOverrideCursor();
            statusBar()->clearMessage();
            showNotice(tr("The recording's floor axis was not estimated: %1").arg(QString::fromStdString(e.what())));
            return;
        }
        paramPanel_->setRecordingAxis(axis.axis);
        QString cached;
        if (project_) {
            try {
                project_->setRecordingAxis(axis);
                cached = tr("; kept in the review project");
            } catch (const std::exception& e) {
                setStatusWarning(tr("The recording's floor axis was not saved: %1").arg(QString::fromStdString(e.what())));
            }
        }
        statusBar()->showMessage(tr("The recording's floor axis: pitch %1\u00b0, roll %2\u00b0 from %3 of %4 sampled "
                                    "frames, %5 disagreeing by more than %6\u00b0%7")
                                     .arg(axis.pitchDeg, 0, 'f', 1)
                                     .arg(axis.rollDeg, 0, 'f', 1)
                                     .arg(axis.framesWithFloor.size())
                                     .arg(axis.framesSampled)
                                     .arg(axis.disagreeing.size())
                                     .arg(tofmpi::kFrameAxisToleranceDeg, 0, 'f', 0)
                                     .arg(cached),
                                 10000);
    }
    paramPanel_->useRecordingAxis();
}

bool MainWindow::applyDefaults(const tofmpi::GroundTruthParams& params)
{
    if (!project_)
        return false;
    try {
        project_->setDefaults(params);
    } catch (const std::exception& e) {
        const QString message = tr("The defaults were not saved: %1").arg(QString::fromStdString(e.what()));
        showNotice(message);
        setStatusWarning(message);
        return false;
    }
    browser_->refresh();
    scheduleQualityScan(); // the summaries of the frames using the defaults are stale
    if (current_ >= 0 && current_ < project_->frameCount() && !project_->frame(current_).params) {
        const tofmpi::GroundTruthParams p = project_->paramsFor(current_);
        paramPanel_->setParams(p, false);
        if (paramsKey(p) != paramsKey(previewParams_))
            requestPreview(p);
    }
    statusBar()->showMessage(tr("Project defaults changed (saved)"), 3000);
    Q_EMIT projectSaved();
    return true;
}

// ---- saving --------------------------------------------------------------------------------

void MainWindow::scheduleProjectSave()
{
    if (project_ && project_->dirty())
        saveTimer_->start();
}

void MainWindow::saveProjectNow()
{
    saveTimer_->stop();
    if (!project_ || !project_->dirty())
        return;
    try {
        project_->save();
    } catch (const std::exception& e) {
        setStatusWarning(tr("The review position was not saved: %1").arg(QString::fromStdString(e.what())));
    }
}

} // namespace tofmpi::gui
