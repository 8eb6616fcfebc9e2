#include "main_window.h"

#include "camera_dialog.h"
#include "cloud_view.h"
#include "depth_view.h"

#include "common/error.h"
#include "geometry/sidecar.h"
#include "io/describe.h"
#include "tofmpi/version.h"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QIcon>
#include <QJsonDocument>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <exception>

namespace tofmpi::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("tofmpi studio"));
    setWindowIcon(QIcon(QStringLiteral(":/tofmpi/tofmpi.svg")));
    setAcceptDrops(true);

    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);

    // Non-modal notice for recording warnings and frame errors.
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
    depthView_ = new DepthView(splitter_);
    cloudView_ = new CloudView(splitter_);
    splitter_->addWidget(depthView_);
    splitter_->addWidget(cloudView_);
    splitter_->setStretchFactor(0, 1);
    splitter_->setStretchFactor(1, 1);
    splitter_->setChildrenCollapsible(false);
    layout->addWidget(splitter_, 1);
    layout->addWidget(createFrameControls());
    setCentralWidget(central);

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

    connect(depthView_, &DepthView::hovered, this, [this](int u, int v, float d) {
        hoverLabel_->setText(DepthView::formatValue(u, v, d));
    });
    connect(depthView_, &DepthView::hoverLeft, this, [this] { hoverLabel_->clear(); });
    connect(cloudView_, &CloudView::rendered, this, [this](double ms) {
        renderLabel_->setText(tr("3D %1 ms").arg(ms, 0, 'f', 0));
    });

    createActions();
    updateControls();
    updateStatus();
    resize(1400, 760);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open recording..."), this, &MainWindow::chooseRecording);
    open->setShortcut(QKeySequence::Open);
    infoAction_ = file->addAction(tr("Recording &info"), this, &MainWindow::showRecordingInfo);
    cameraAction_ = file->addAction(tr("&Camera intrinsics..."), this, &MainWindow::editCamera);
    cameraAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    infoAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);

    QMenu* frame = menuBar()->addMenu(tr("F&rame"));
    prevAction_ = frame->addAction(tr("&Previous"), this, &MainWindow::previousFrame);
    prevAction_->setShortcut(Qt::Key_Left);
    nextAction_ = frame->addAction(tr("&Next"), this, &MainWindow::nextFrame);
    nextAction_->setShortcut(Qt::Key_Right);
    firstAction_ = frame->addAction(tr("&First"), this, &MainWindow::firstFrame);
    firstAction_->setShortcut(Qt::Key_Home);
    lastAction_ = frame->addAction(tr("&Last"), this, &MainWindow::lastFrame);
    lastAction_->setShortcut(Qt::Key_End);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    resetViewAction_ = view->addAction(tr("&Reset 3D view"), cloudView_, &CloudView::resetCamera);
    resetViewAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About tofmpi studio"), this, [this] {
        QMessageBox::about(this, tr("About tofmpi studio"),
                           tr("<b>tofmpi studio</b> %1<br>Ground truth for ToF multipath "
                              "planar correction.<br>Qt %2")
                               .arg(QStringLiteral(TOFMPI_VERSION), QString::fromLatin1(qVersion())));
    });
}

QWidget* MainWindow::createFrameControls()
{
    auto* controls = new QWidget(this);
    auto* row = new QHBoxLayout(controls);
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
    spinBox_ = new QSpinBox(controls);
    spinBox_->setToolTip(tr("Frame index (0-based)"));
    spinBox_->setKeyboardTracking(false);
    countLabel_ = new QLabel(controls);
    row->addWidget(new QLabel(tr("Frame"), controls));
    row->addWidget(prevButton_);
    row->addWidget(slider_, 1);
    row->addWidget(nextButton_);
    row->addWidget(spinBox_);
    row->addWidget(countLabel_);

    connect(prevButton_, &QToolButton::clicked, this, &MainWindow::previousFrame);
    connect(nextButton_, &QToolButton::clicked, this, &MainWindow::nextFrame);
    connect(slider_, &QSlider::valueChanged, this, &MainWindow::showFrame);
    connect(spinBox_, qOverload<int>(&QSpinBox::valueChanged), this, &MainWindow::showFrame);
    return controls;
}

int MainWindow::frameCount() const { return recording_ ? recording_->frameCount() : 0; }

bool MainWindow::openRecording(const QString& path, QString* error)
{
    return open(path, tofmpi::OpenOptions{}, error, false);
}

bool MainWindow::openRecording(const QString& path, const tofmpi::OpenOptions& options, QString* error)
{
    return open(path, options, error, false);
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
                      bool keepView)
{
    std::unique_ptr<tofmpi::Recording> opened;
    QString message;
    try {
        opened = tofmpi::openRecording(path.toStdString(), options);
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

    const int keepFrame = keepView ? current_ : 0;
    options_ = options;
    recording_ = std::move(opened);
    frame_.reset();
    path_ = path;
    current_ = -1;
    setWindowTitle(tr("%1 \u2014 tofmpi studio").arg(QFileInfo(path).fileName()));

    const auto& warnings = recording_->info().warnings;
    if (warnings.empty()) {
        hideNotice();
        setStatusWarning(QString());
    } else {
        QStringList lines;
        for (const auto& w : warnings)
            lines << QString::fromStdString(w);
        showNotice(lines.join(QLatin1Char('\n')));
        setStatusWarning(lines.join(QLatin1Char('\n')));
    }
    updateControls();
    if (!keepView)
        cloudView_->resetCamera();
    showFrame(std::clamp(keepFrame, 0, recording_->frameCount() - 1));
    Q_EMIT recordingOpened(path);
    return true;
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
    return open(path_, options, error, true);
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
    recording_.reset();
    frame_.reset();
    path_.clear();
    current_ = -1;
    depthView_->clear();
    cloudView_->clear();
    hideNotice();
    setStatusWarning(QString());
    setWindowTitle(tr("tofmpi studio"));
    updateControls();
    updateStatus();
}

void MainWindow::showFrame(int index)
{
    if (!recording_)
        return;
    index = std::clamp(index, 0, recording_->frameCount() - 1);
    if (index == current_ && frame_) {
        updateControls();
        return;
    }
    current_ = index;
    updateControls();
    try {
        tofmpi::Frame frame = recording_->readFrame(index);
        depthView_->setDepth(frame.depth);
        try {
            const tofmpi::PointCloud cloud = tofmpi::frameCloud(frame);
            cloudView_->setCloud(cloud, frame.camera.depthKind, depthView_->range());
        } catch (const std::exception& e) {
            cloudView_->clear();
            showNotice(tr("Frame %1: no 3D view: %2").arg(index).arg(QString::fromStdString(e.what())));
        }
        frame_ = std::move(frame);
    } catch (const std::exception& e) {
        const QString message = QString::fromStdString(e.what());
        frame_.reset();
        depthView_->clear();
        cloudView_->clear();
        showNotice(message);
        setStatusWarning(message);
    }
    updateStatus();
    Q_EMIT frameShown(index);
}

void MainWindow::nextFrame() { if (recording_) showFrame(std::min(current_ + 1, frameCount() - 1)); }
void MainWindow::previousFrame() { if (recording_) showFrame(std::max(current_ - 1, 0)); }
void MainWindow::firstFrame() { showFrame(0); }
void MainWindow::lastFrame() { showFrame(frameCount() - 1); }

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
    if (infoAction_) {
        infoAction_->setEnabled(has);
        cameraAction_->setEnabled(has);
        prevAction_->setEnabled(has);
        nextAction_->setEnabled(has);
        firstAction_->setEnabled(has);
        lastAction_->setEnabled(has);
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
    fileLabel_->setToolTip(path_);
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
        tr("Recordings (*.bin *.raw *.pcd *.png);;All files (*)"));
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

void MainWindow::keyPressEvent(QKeyEvent* event)
{
    if (event->modifiers() == Qt::NoModifier || event->modifiers() == Qt::KeypadModifier) {
        if (event->key() == Qt::Key_Right) {
            nextFrame();
            return event->accept();
        }
        if (event->key() == Qt::Key_Left) {
            previousFrame();
            return event->accept();
        }
    }
    QMainWindow::keyPressEvent(event);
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

} // namespace tofmpi::gui
