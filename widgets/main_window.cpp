// MainWindow: construction, opening recordings and their review projects, frame stepping,
// the notice and the status bar. Menus, keys and settings are in main_window_menus.cpp; the
// review logic (decisions, parameters, live preview, the model) in main_window_review.cpp.

#include "main_window.h"

#include "camera_dialog.h"
#include "cloud_view.h"
#include "depth_view.h"
#include "filmstrip.h"
#include "frame_browser.h"
#include "gt_worker.h"
#include "model_bar.h"
#include "model_runner.h"
#include "parameter_panel.h"
#include "model_scanner.h"
#include "quality_scanner.h"
#include "view_panels.h"

#include "common/error.h"
#include "geometry/sidecar.h"
#include "io/describe.h"
#include "io/reader_table.h"
#include "io/topic_recording.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QCryptographicHash>
#include <QDir>
#include <QStandardPaths>
#include <QDialog>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QIcon>
#include <QJsonDocument>
#include <QLabel>
#include <QInputDialog>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QGuiApplication>
#include <QScreen>
#include <QScrollArea>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <exception>

namespace tofmpi::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("tofmpi studio"));
    setWindowIcon(QIcon(QStringLiteral(":/tofmpi/tofmpi.svg")));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    qRegisterMetaType<tofmpi::gui::GtOutcome>();

    undo_ = new QUndoStack(this);
    worker_ = new GroundTruthWorker(this);
    model_ = new ModelRunner(this);
    qRegisterMetaType<tofmpi::gui::ModelOutcome>();
    saveTimer_ = new QTimer(this);
    saveTimer_->setSingleShot(true);
    saveTimer_->setInterval(1500);
    connect(saveTimer_, &QTimer::timeout, this, &MainWindow::saveProjectNow);

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);

    // Non-modal notice for recording warnings, project problems and frame errors.
    notice_ = new QFrame(central);
    notice_->setObjectName(QStringLiteral("notice"));
    notice_->setStyleSheet(QStringLiteral(
        "#notice { background: #fff3c4; border: 1px solid #d8b640; border-radius: 3px; }"
        "#notice QLabel { color: #3a3000; }"));
    auto* noticeLayout = new QHBoxLayout(notice_);
    noticeLayout->setContentsMargins(8, 4, 4, 4);
    noticeLabel_ = new QLabel(notice_);
    noticeLabel_->setWordWrap(true);
    noticeLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* closeNotice = new QToolButton(notice_);
    closeNotice->setAutoRaise(true);
    closeNotice->setText(QStringLiteral("\u00d7"));
    closeNotice->setToolTip(tr("Hide this notice"));
    connect(closeNotice, &QToolButton::clicked, this, &MainWindow::hideNotice);
    noticeLayout->addWidget(noticeLabel_, 1);
    noticeLayout->addWidget(closeNotice, 0, Qt::AlignTop);
    notice_->hide();
    layout->addWidget(notice_);

    splitter_ = new QSplitter(Qt::Horizontal, central);
    splitter_->setObjectName(QStringLiteral("viewSplitter"));
    depthPanel_ = new DepthPanel(splitter_);
    cloudPanel_ = new CloudPanel(splitter_);
    splitter_->addWidget(depthPanel_);
    splitter_->addWidget(cloudPanel_);
    splitter_->setStretchFactor(0, 3);
    splitter_->setStretchFactor(1, 2);
    splitter_->setChildrenCollapsible(false);
    layout->addWidget(splitter_, 1);
    layout->addWidget(createFrameControls());
    setCentralWidget(central);

    browser_ = new FrameBrowser(this);
    auto* browserDock = new QDockWidget(tr("Frames"), this);
    browserDock->setObjectName(QStringLiteral("framesDock"));
    browserDock->setWidget(browser_);
    addDockWidget(Qt::LeftDockWidgetArea, browserDock);
    paramPanel_ = new ParameterPanel(this);
    auto* paramDock = new QDockWidget(tr("Ground truth"), this);
    paramDock->setObjectName(QStringLiteral("groundTruthDock"));
    auto* paramScroll = new QScrollArea(paramDock); // a low screen (768 rows) scrolls the panel
    paramScroll->setWidget(paramPanel_);
    paramScroll->setWidgetResizable(true);
    paramScroll->setFrameShape(QFrame::NoFrame);
    paramScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    paramScroll->setMinimumWidth(paramPanel_->minimumSizeHint().width() + 14);
    paramDock->setWidget(paramScroll);
    addDockWidget(Qt::RightDockWidgetArea, paramDock);
    // The side docks run to the bottom; the overview dock lies under the views only.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    fileLabel_ = new QLabel(this);
    frameLabel_ = new QLabel(this);
    intrinsicsLabel_ = new QLabel(this);
    renderLabel_ = new QLabel(this);
    hoverLabel_ = new QLabel(this);
    warningLabel_ = new QLabel(this);
    warningLabel_->setStyleSheet(QStringLiteral("color: #b35c00;"));
    warningLabel_->hide();
    hoverLabel_->setMinimumWidth(170);
    statusBar()->addWidget(fileLabel_);
    statusBar()->addWidget(frameLabel_);
    statusBar()->addWidget(intrinsicsLabel_, 1);
    statusBar()->addPermanentWidget(warningLabel_);
    statusBar()->addPermanentWidget(renderLabel_);
    statusBar()->addPermanentWidget(hoverLabel_);

    // Linked selection: the hovered 2D pixel is marked in 3D and in the other 2D view; a point
    // picked in 3D is marked in 2D.
    connect(depthPanel_, &DepthPanel::hovered, this, [this](int u, int v, float d, bool signedValue) {
        hoverLabel_->setText(signedValue ? DepthView::formatSigned(u, v, d, true)
                                         : DepthView::formatValue(u, v, d));
        depthPanel_->setMarker(QPoint(u, v));
        cloudView()->setMarker(QPoint(u, v));
    });
    connect(depthPanel_, &DepthPanel::hoverLeft, this, [this] { hoverLabel_->clear(); });
    connect(depthPanel_, &DepthPanel::colorMapChanged, cloudView(), &CloudView::setColorMap);
    connect(cloudView(), &CloudView::pointPicked, this, [this](int u, int v) {
        depthPanel_->setMarker(QPoint(u, v));
        const float d = depthPanel_->rawDepthAt(u, v);
        hoverLabel_->setText(tr("3D pick %1").arg(DepthView::formatValue(u, v, d)));
    });
    connect(cloudView(), &CloudView::rendered, this, [this](double ms) {
        renderLabel_->setText(tr("3D %1 ms").arg(ms, 0, 'f', 0));
        onRendered();
    });
    connect(browser_, &FrameBrowser::frameActivated, this, &MainWindow::showFrame);
    connect(browser_, &FrameBrowser::nextPendingRequested, this, &MainWindow::nextPending);
    setupTriage();
    connect(paramPanel_, &ParameterPanel::previewRequested, this, &MainWindow::requestPreview);
    connect(paramPanel_, &ParameterPanel::editFinished, this, [this](const tofmpi::GroundTruthParams& p) {
        if (!reviewed(current_))
            return;
        pushParams({current_}, p, "params", tr("Set the parameters of frame %1").arg(current_));
    });
    connect(paramPanel_, &ParameterPanel::copyFromPreviousRequested, this, &MainWindow::copyFromPrevious);
    connect(paramPanel_, &ParameterPanel::applyToFollowingRequested, this, &MainWindow::applyToFollowing);
    connect(paramPanel_, &ParameterPanel::resetToDefaultsRequested, this, &MainWindow::resetToDefaults);
    connect(paramPanel_, &ParameterPanel::makeDefaultsRequested, this, &MainWindow::makeDefaults);
    connect(paramPanel_, &ParameterPanel::recordingAxisRequested, this, &MainWindow::useRecordingAxis);
    connect(worker_, &GroundTruthWorker::finished, this, &MainWindow::onWorkerFinished);
    connect(worker_, &GroundTruthWorker::busyChanged, paramPanel_, &ParameterPanel::setBusy);
    connect(model_, &ModelRunner::finished, this, &MainWindow::onModelFinished);
    modelBar_ = new ModelBar(model_, this);
    addToolBar(Qt::TopToolBarArea, modelBar_);
    connect(modelBar_, &ModelBar::loadRequested, this, &MainWindow::chooseModel);
    connect(modelBar_, &ModelBar::runRequested, this, &MainWindow::runModel);
    connect(model_, &ModelRunner::modelsChanged, this, [this] { // model B unloaded, or made A
        if (comparePath_.isEmpty())
            return;
        if (!model_->modelPaths().contains(comparePath_) || comparePath_ == model_->modelPath())
            setCompareModel(QString());
        else {
            const QString a = QFileInfo(model_->modelPath()).fileName(), b = QFileInfo(comparePath_).fileName();
            depthPanel_->setCompareMode(true, a, b);
            cloudPanel_->setCaptions(tr("A: %1").arg(a), tr("B: %1").arg(b));
        }
    });
    connect(modelBar_, &ModelBar::activeModelChanged, this, [this] {
        clearCorrected();
        requestModel();
    });
    connect(modelBar_, &ModelBar::cancelled, this, [this] {
        statusBar()->showMessage(tr("Model run cancelled"), 4000);
    });
    // The corrected cloud beside the main one: same colours, marker and picking.
    CloudView* correctedView = cloudPanel_->correctedView();
    connect(depthPanel_, &DepthPanel::colorMapChanged, correctedView, &CloudView::setColorMap);
    connect(depthPanel_, &DepthPanel::hovered, correctedView,
            [correctedView](int u, int v) { correctedView->setMarker(QPoint(u, v)); });
    CloudView* comparedView = cloudPanel_->comparedView();
    connect(depthPanel_, &DepthPanel::colorMapChanged, comparedView, &CloudView::setColorMap);
    connect(depthPanel_, &DepthPanel::hovered, comparedView,
            [comparedView](int u, int v) { comparedView->setMarker(QPoint(u, v)); });
    connect(comparedView, &CloudView::pointPicked, this, [this](int u, int v) {
        depthPanel_->setMarker(QPoint(u, v));
        cloudView()->setMarker(QPoint(u, v));
        const float d = compared_.empty() ? 0.f : compared_.at<float>(v, u);
        hoverLabel_->setText(tr("3D pick (model B) %1").arg(DepthView::formatValue(u, v, d)));
    });
    connect(correctedView, &CloudView::pointPicked, this, [this](int u, int v) {
        depthPanel_->setMarker(QPoint(u, v));
        cloudView()->setMarker(QPoint(u, v));
        const float d = corrected_.empty() ? 0.f : corrected_.at<float>(v, u);
        hoverLabel_->setText(tr("3D pick (corrected) %1").arg(DepthView::formatValue(u, v, d)));
    });

    createActions();
    // 1600 x 900, or the screen's available area when that is smaller (a 1366 x 768 laptop).
    QSize size(1600, 900);
    if (const QScreen* screen = QGuiApplication::primaryScreen())
        size = size.boundedTo(screen->availableGeometry().size());
    resize(size);
    restoreLayout();
    updateControls();
    updateStatus();
}

MainWindow::~MainWindow()
{
    worker_->cancelAll();
    scanner_->cancel();
    modelScanner_->cancel();
    filmstrip_->setRecording(nullptr, nullptr);
    saveProjectNow();
    // The frame browser (a child widget, destroyed after the members) must not read the project
    // once it is gone: its view asks the model for rows while it is torn down (found by ASan).
    browser_->setProject(nullptr);
}

DepthView* MainWindow::depthView() const { return depthPanel_->rawView(); }
CloudView* MainWindow::cloudView() const { return cloudPanel_->view(); }

QWidget* MainWindow::createFrameControls()
{
    auto* controls = new QWidget(this);
    auto* column = new QVBoxLayout(controls);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    filmstrip_ = new Filmstrip(controls);
    column->addWidget(filmstrip_);
    auto* row = new QHBoxLayout;
    column->addLayout(row);
    row->setContentsMargins(0, 0, 0, 0);
    prevButton_ = new QToolButton(controls);
    prevButton_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekBackward));
    prevButton_->setToolTip(tr("Previous frame (Left)"));
    nextButton_ = new QToolButton(controls);
    nextButton_->setIcon(style()->standardIcon(QStyle::SP_MediaSeekForward));
    nextButton_->setToolTip(tr("Next frame (Right)"));
    slider_ = new QSlider(Qt::Horizontal, controls);
    slider_->setTracking(true);
    slider_->setPageStep(10);
    slider_->setFocusPolicy(Qt::NoFocus); // Left / Right belong to the window's shortcuts
    spinBox_ = new QSpinBox(controls);
    spinBox_->setToolTip(tr("Frame index (0-based)"));
    spinBox_->setKeyboardTracking(false);
    countLabel_ = new QLabel(controls);
    statusBadge_ = new QLabel(controls);
    statusBadge_->setMinimumWidth(90);
    statusBadge_->setAlignment(Qt::AlignCenter);
    row->addWidget(new QLabel(tr("Frame"), controls));
    row->addWidget(prevButton_);
    row->addWidget(slider_, 1);
    row->addWidget(nextButton_);
    row->addWidget(spinBox_);
    row->addWidget(countLabel_);
    row->addWidget(statusBadge_);

    connect(prevButton_, &QToolButton::clicked, this, &MainWindow::previousFrame);
    connect(nextButton_, &QToolButton::clicked, this, &MainWindow::nextFrame);
    connect(slider_, &QSlider::valueChanged, this, &MainWindow::showFrame);
    connect(spinBox_, qOverload<int>(&QSpinBox::valueChanged), this, &MainWindow::showFrame);
    return controls;
}

int MainWindow::frameCount() const { return recording_ ? recording_->frameCount() : 0; }

bool MainWindow::openRecording(const QString& path, QString* error)
{
    return open(path, tofmpi::OpenOptions{}, error, false, {});
}

bool MainWindow::openRecording(const QString& path, const tofmpi::OpenOptions& options,
                               QString* error, const QString& projectPath)
{
    return open(path, options, error, false, projectPath);
}

void MainWindow::reportError(const QString& title, const QString& message, QString* error)
{
    setStatusWarning(message);
    if (error)
        *error = message;
    else
        QMessageBox::critical(this, title, message);
}

bool MainWindow::open(const QString& path, const tofmpi::OpenOptions& options, QString* error,
                      bool keepView, const QString& projectPath)
{
    std::unique_ptr<tofmpi::Recording> opened;
    QString message;
    tofmpi::OpenOptions chosen = options;
    if (!keepView && !chooseTopic(path, projectPath, chosen))
        return false; // the user cancelled the topic choice
    try {
        opened = tofmpi::openRecording(path.toStdString(), chosen);
        if (!opened || opened->frameCount() <= 0)
            message = tr("%1: the recording has no frames").arg(path);
    } catch (const tofmpi::Error& e) {
        message = QString::fromStdString(e.what());
    } catch (const std::exception& e) {
        message = tr("%1: unexpected error: %2").arg(path, QString::fromStdString(e.what()));
    }
    if (!message.isEmpty()) {
        reportError(tr("Cannot open recording"), message, error);
        return false;
    }

    worker_->cancelAll();
    scanner_->cancel(); // it scans the recording about to be replaced
    modelScanner_->cancel();
    filmstrip_->setRecording(nullptr, nullptr);
    saveProjectNow();
    const bool sameFile = keepView && path == path_;
    const int keepFrame = sameFile ? current_ : 0;
    const QString keepProject = sameFile && project_ ? QString::fromStdString(project_->path()) : projectPath;
    options_ = chosen;
    recording_ = std::move(opened);
    frame_.reset();
    shownResult_.reset();
    cache_.clear();
    path_ = path;
    current_ = -1;
    setWindowTitle(tr("%1 \u2014 tofmpi studio").arg(QFileInfo(path).fileName()));

    QStringList notices;
    for (const auto& w : recording_->info().warnings)
        notices << QString::fromStdString(w);
    if (!sameFile)
        undo_->clear();
    openProject(keepProject);
    if (project_ && !recording_->info().topic.empty()) {
        try { // remembered, so that the next opening (and export-dataset) reads the same topic
            project_->setRecordingTopic(recording_->info().topic);
        } catch (const tofmpi::Error& e) {
            notices << QString::fromStdString(e.what());
        }
    }
    if (project_ && !project_->recordingCheck().matches && !project_->recordingCheck().message.empty())
        notices << tr("Review project: %1").arg(QString::fromStdString(project_->recordingCheck().message));
    if (!project_)
        notices << projectError_;
    else
        notices << projectNote_;
    notices.removeAll(QString());
    if (notices.isEmpty()) {
        hideNotice();
        setStatusWarning(QString());
    } else {
        showNotice(notices.join(QLatin1Char('\n')));
        setStatusWarning(notices.join(QLatin1Char('\n')));
    }
    browser_->setProject(project_.get());
    filmstrip_->setRecording(recording_, project_.get());
    browser_->setScanProgress(0, 0, false);
    scheduleQualityScan(); // the table's quality, once the first frame is shown
    updateControls();
    if (!keepView)
        cloudView()->resetCamera();
    int start = keepFrame;
    if (!sameFile && project_)
        start = project_->currentFrame();
    showFrame(std::clamp(start, 0, recording_->frameCount() - 1));
    QTimer::singleShot(0, this, [this] { fitViewsToImage(); }); // the views' widths by the image's aspect
    addRecentFile(QFileInfo(path).absoluteFilePath());
    Q_EMIT recordingOpened(path);
    return true;
}

bool MainWindow::chooseTopic(const QString& path, const QString& projectPath, tofmpi::OpenOptions& options)
{
    if (!options.topic.empty())
        return true;
    try {
        const QString pp = projectPath.isEmpty()
                               ? QString::fromStdString(tofmpi::reviewProjectPathFor(path.toStdString(), nullptr))
                               : projectPath;
        if (QFileInfo::exists(pp)) {
            const std::string topic = tofmpi::ReviewProject::load(pp.toStdString()).recordingTopic();
            if (!topic.empty()) {
                options.topic = topic;
                return true;
            }
        }
        std::vector<tofmpi::DepthTopicCandidate> metric;
        for (const auto& c : tofmpi::depthTopicCandidates(path.toStdString(), options))
            if (c.metric)
                metric.push_back(c);
        if (metric.size() < 2)
            return true; // one (or none: the opening says why)
        QStringList labels;
        for (const auto& c : metric)
            labels << tr("%1 \u2014 %2, %3x%4, frames: %5")
                          .arg(QString::fromStdString(c.name),
                               c.encoding.empty() ? QStringLiteral("PointCloud2") : QString::fromStdString(c.encoding))
                          .arg(c.width)
                          .arg(c.height)
                          .arg(qulonglong(c.messages));
        int pick = -1;
        if (topicChooser_) {
            pick = topicChooser_(path, labels);
        } else {
            bool ok = false;
            const QString item = QInputDialog::getItem(
                this, tr("Depth topic"),
                tr("%1 holds several depth topics. Which one is reviewed? (The choice is kept in the review project.)")
                    .arg(QFileInfo(path).fileName()),
                labels, 0, false, &ok);
            pick = ok ? int(labels.indexOf(item)) : -1;
        }
        if (pick < 0 || pick >= int(metric.size()))
            return false;
        options.topic = metric[std::size_t(pick)].name;
    } catch (const tofmpi::Error&) {
        // The opening reports what is wrong with the file.
    }
    return true;
}

void MainWindow::openProject(const QString& projectPath)
{
    project_.reset();
    paramPanel_->setRecordingAxis(std::nullopt);
    projectError_.clear();
    projectNote_.clear();
    try {
        std::string note;
        const QString path = projectPath.isEmpty()
                                 ? QString::fromStdString(tofmpi::reviewProjectPathFor(path_.toStdString(), &note))
                                 : projectPath;
        projectNote_ = QString::fromStdString(note);
        auto project = std::make_unique<tofmpi::ReviewProject>(tofmpi::ReviewProject::openOrCreate(
            path_.toStdString(), recording_->frameCount(), tofmpi::GroundTruthParams{},
            path.toStdString()));
        project->lockForWriting(); // one writer at a time (a second studio, tofmpi review --set)
        project_ = std::move(project);
        if (project_->recordingAxis() && project_->recordingCheck().matches)
            paramPanel_->setRecordingAxis(project_->recordingAxis()->axis);
    } catch (const std::exception& e) {
        // The file is left as it is; the recording is shown without review.
        projectError_ =
            tr("%1\nThe review project was not opened and is left untouched; decisions are "
               "disabled. Move or repair the file, or open the recording with --project FILE.")
                .arg(QString::fromStdString(e.what()));
    }
}

bool MainWindow::applyCamera(const tofmpi::CameraModel& camera, bool saveSidecar, QString* error)
{
    if (!recording_)
        return false;
    if (saveSidecar) {
        const std::string side = tofmpi::cameraSidecarPath(path_.toStdString());
        try {
            tofmpi::writeCameraJson(side, camera);
        } catch (const tofmpi::Error& e) {
            reportError(tr("Cannot save the camera"), QString::fromStdString(e.what()), error);
            return false;
        }
    }
    tofmpi::OpenOptions options = options_;
    options.camera = camera;
    options.depthKind = camera.depthKind;
    options.cameraPreset.clear();
    return open(path_, options, error, true, {});
}

void MainWindow::editCamera()
{
    if (!recording_)
        return;
    CameraDialog dialog(recording_->info().camera,
                        QString::fromStdString(tofmpi::cameraSidecarPath(path_.toStdString())), this);
    if (dialog.exec() == QDialog::Accepted)
        applyCamera(dialog.camera(), dialog.saveAsSidecar());
}

void MainWindow::closeRecording()
{
    worker_->cancelAll();
    cancelQualityScan();
    cancelModelScan();
    filmstrip_->setRecording(nullptr, nullptr);
    saveProjectNow();
    undo_->clear();
    project_.reset();
    paramPanel_->setRecordingAxis(std::nullopt);
    browser_->setProject(nullptr);
    recording_.reset();
    frame_.reset();
    shownResult_.reset();
    cache_.clear();
    path_.clear();
    current_ = -1;
    depthPanel_->clear();
    cloudView()->clear();
    paramPanel_->clearResult();
    hideNotice();
    setStatusWarning(QString());
    setWindowTitle(tr("tofmpi studio"));
    updateControls();
    updateStatus();
}

void MainWindow::nextFrame() { if (recording_) showFrame(std::min(current_ + 1, frameCount() - 1)); }
void MainWindow::previousFrame() { if (recording_) showFrame(std::max(current_ - 1, 0)); }
void MainWindow::firstFrame() { showFrame(0); }
void MainWindow::lastFrame() { showFrame(frameCount() - 1); }

void MainWindow::nextPending()
{
    if (!project_)
        return;
    const int next = project_->nextPending(current_);
    if (next < 0 || next >= frameCount()) {
        statusBar()->showMessage(tr("No pending frame left"), 4000);
        return;
    }
    showFrame(next);
}

void MainWindow::updateControls()
{
    const int n = frameCount();
    const bool has = n > 0;
    {
        const QSignalBlocker b1(slider_);
        const QSignalBlocker b2(spinBox_);
        slider_->setRange(0, std::max(0, n - 1));
        spinBox_->setRange(0, std::max(0, n - 1));
        slider_->setValue(std::max(0, current_));
        spinBox_->setValue(std::max(0, current_));
    }
    slider_->setEnabled(n > 1);
    spinBox_->setEnabled(n > 1);
    prevButton_->setEnabled(has && current_ > 0);
    nextButton_->setEnabled(has && current_ < n - 1);
    countLabel_->setText(has ? tr("of %1").arg(n) : QString());
    for (QAction* a : recordingActions_)
        a->setEnabled(has);
    for (QAction* a : reviewActions_)
        a->setEnabled(has && project_);
    paramPanel_->setEnabled(has);
    if (project_ && current_ >= 0 && current_ < project_->frameCount()) {
        const auto& f = project_->frame(current_);
        statusBadge_->setText(statusDisplayName(f.status));
        statusBadge_->setStyleSheet(QStringLiteral("QLabel { color: white; background: %1; "
                                                   "border-radius: 3px; padding: 2px 6px; }")
                                        .arg(statusColor(f.status).name()));
        statusBadge_->setToolTip(QString::fromStdString(f.note));
    } else {
        statusBadge_->setText(has ? tr("no review") : QString());
        statusBadge_->setStyleSheet(QString());
    }
}

void MainWindow::updateStatus()
{
    if (!recording_) {
        fileLabel_->setText(tr("No recording (File > Open recording...)"));
        frameLabel_->clear();
        intrinsicsLabel_->clear();
        return;
    }
    const auto& info = recording_->info();
    fileLabel_->setText(tr("%1 [%2, %3\u00d7%4]")
                            .arg(QFileInfo(path_).fileName(),
                                 QString::fromStdString(tofmpi::formatName(info.format)))
                            .arg(info.width)
                            .arg(info.height));
    fileLabel_->setToolTip(path_ + (project_ ? tr("\nreview: %1").arg(QString::fromStdString(project_->path()))
                                             : QString()));
    frameLabel_->setText(tr("frame %1 of %2").arg(current_).arg(info.frames));
    const tofmpi::CameraModel& cam = frame_ ? frame_->camera : info.camera;
    QString source = QString::fromStdString(tofmpi::intrinsicsSourceName(cam.source));
    if (!cam.sourceDetail.empty())
        source += QStringLiteral(" (%1)").arg(QString::fromStdString(cam.sourceDetail));
    intrinsicsLabel_->setText(
        tr("intrinsics: %1, fx %2 fy %3 cx %4 cy %5, %6 depth")
            .arg(source)
            .arg(cam.K.fx, 0, 'f', 1)
            .arg(cam.K.fy, 0, 'f', 1)
            .arg(cam.K.cx, 0, 'f', 1)
            .arg(cam.K.cy, 0, 'f', 1)
            .arg(QString::fromStdString(tofmpi::depthKindName(cam.depthKind))));
}

void MainWindow::showNotice(const QString& text)
{
    noticeLabel_->setText(text);
    notice_->show();
}

void MainWindow::setStatusWarning(const QString& text)
{
    // A label rather than QStatusBar::showMessage: a temporary message shown while the window
    // is still hidden is painted over the normal status widgets once it appears.
    if (text.isEmpty()) {
        warningLabel_->clear();
        warningLabel_->hide();
        return;
    }
    QString first = text.section(QLatin1Char('\n'), 0, 0);
    if (!path_.isEmpty())
        first.replace(path_, QFileInfo(path_).fileName()); // the tooltip has the full path
    const int count = int(text.count(QLatin1Char('\n'))) + 1;
    QString shown = first.size() > 48 ? first.left(45) + QStringLiteral("...") : first;
    if (count > 1)
        shown += tr(" (+%1 more)").arg(count - 1);
    warningLabel_->setText(QStringLiteral("\u26a0 ") + shown);
    warningLabel_->setToolTip(text);
    warningLabel_->show();
}

QString MainWindow::statusWarning() const { return warningLabel_->toolTip(); }

void MainWindow::hideNotice()
{
    noticeLabel_->clear();
    notice_->hide();
}

QString MainWindow::noticeText() const
{
    return notice_->isHidden() ? QString() : noticeLabel_->text();
}

QString MainWindow::hoverText() const { return hoverLabel_->text(); }

void MainWindow::chooseRecording()
{
    const QString dir = path_.isEmpty() ? QString() : QFileInfo(path_).absolutePath();
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open recording"), dir,
        tr("Recordings (%1);;All files (*)").arg(QString::fromStdString(tofmpi::recordingFilePatterns())));
    if (!path.isEmpty())
        openRecording(path);
}

void MainWindow::showRecordingInfo()
{
    if (!recording_)
        return;
    QString text;
    try {
        text = QString::fromUtf8(
            QJsonDocument(tofmpi::describeRecording(*recording_)).toJson(QJsonDocument::Indented));
    } catch (const std::exception& e) {
        text = QString::fromStdString(e.what());
    }
    auto* view = new QPlainTextEdit;
    view->setAttribute(Qt::WA_DeleteOnClose);
    view->setWindowTitle(tr("Recording info \u2014 %1").arg(QFileInfo(path_).fileName()));
    view->setReadOnly(true);
    view->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    view->setPlainText(text);
    view->resize(560, 640);
    view->show();
    connect(this, &QObject::destroyed, view, &QWidget::close);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const auto urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile()) {
        event->acceptProposedAction();
        openRecording(urls.front().toLocalFile());
    }
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (trainingRunning() &&
        QMessageBox::question(this, tr("Quit"),
                              tr("A model is training (Model > Train on accepted frames...). Quit anyway? The run is "
                                 "cancelled; its weights so far stay in its checkpoint.")) != QMessageBox::Yes) {
        event->ignore();
        return;
    }
    worker_->cancelAll();
    saveProjectNow();
    saveLayout();
    QMainWindow::closeEvent(event);
}

} // namespace tofmpi::gui
