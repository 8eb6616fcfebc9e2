#pragma once
/// @file main_window.h
/// tofmpi-studio's main window: a recording opened through tofmpi::openRecording, a frame
/// slider with spin box and previous / next buttons (Left / Right keys step too), the depth
/// image (left) and its point cloud (right) in a splitter, and a status bar with the file,
/// frame, intrinsics source, 3D render time and the depth under the cursor.

#include "io/frame.h"
#include "io/recording.h"

#include <QMainWindow>
#include <QString>

#include <memory>
#include <optional>

class QAction;
class QFrame;
class QLabel;
class QSlider;
class QSpinBox;
class QSplitter;
class QToolButton;

namespace tofmpi::gui {

class CloudView;
class DepthView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a recording and shows its first frame. On failure the current recording (if any)
    /// stays open, false is returned and the message (naming the file) goes to *error when
    /// given, otherwise to a message box. Never throws.
    bool openRecording(const QString& path, QString* error = nullptr);
    /// Same, with explicit open options (format, size, intrinsics, depth kind).
    bool openRecording(const QString& path, const tofmpi::OpenOptions& options,
                       QString* error = nullptr);
    /// Re-opens the current recording with user intrinsics (source User), keeping the frame
    /// and the 3D view; with `saveSidecar` also writes them as the recording's .camera.json.
    /// False (message in *error or a message box) if saving or re-opening fails.
    bool applyCamera(const tofmpi::CameraModel& camera, bool saveSidecar, QString* error = nullptr);
    /// The options the current recording was opened with.
    const tofmpi::OpenOptions& openOptions() const { return options_; }
    /// Closes the recording and clears the views.
    void closeRecording();

    DepthView* depthView() const { return depthView_; }
    CloudView* cloudView() const { return cloudView_; }
    QSlider* frameSlider() const { return slider_; }
    QSpinBox* frameSpinBox() const { return spinBox_; }
    QSplitter* splitter() const { return splitter_; }

    bool hasRecording() const { return bool(recording_); }
    const tofmpi::Recording* recording() const { return recording_.get(); }
    QString recordingPath() const { return path_; }
    int frameCount() const;
    /// Index of the frame shown, -1 without a recording.
    int currentFrame() const { return current_; }
    /// The frame shown, or nullptr.
    const tofmpi::Frame* frame() const { return frame_ ? &*frame_ : nullptr; }
    /// Text of the non-modal notice (recording warnings, frame errors); empty when hidden.
    QString noticeText() const;
    /// Full text of the status bar's warning field (recording warnings, last error).
    QString statusWarning() const;
    /// Text of the status bar's hovered-value field ("u, v: 1234 mm").
    QString hoverText() const;

public Q_SLOTS:
    /// Reads frame `index` (clamped to the recording) and updates both views. Errors reading
    /// the frame are shown in the notice and the status bar.
    void showFrame(int index);
    void nextFrame();
    void previousFrame();
    void firstFrame();
    void lastFrame();
    /// File > Open recording...: asks for a file and opens it (errors in a message box).
    void chooseRecording();
    /// File > Recording info: the recording described as JSON, in a non-modal window.
    void showRecordingInfo();
    /// File > Camera intrinsics...: edit fx, fy, cx, cy, distortion and depth kind.
    void editCamera();
    void showNotice(const QString& text);
    void hideNotice();

Q_SIGNALS:
    void recordingOpened(const QString& path);
    void frameShown(int index);

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    /// Left / Right step frames even when a shortcut did not fire (no active window).
    void keyPressEvent(QKeyEvent* event) override;

private:
    void createActions();
    QWidget* createFrameControls();
    void updateControls();
    void updateStatus();
    void setStatusWarning(const QString& text);
    bool open(const QString& path, const tofmpi::OpenOptions& options, QString* error,
              bool keepView);
    void reportError(const QString& title, const QString& message, QString* error);

    std::unique_ptr<tofmpi::Recording> recording_;
    tofmpi::OpenOptions options_;
    std::optional<tofmpi::Frame> frame_;
    QString path_;
    int current_ = -1;

    DepthView* depthView_ = nullptr;
    CloudView* cloudView_ = nullptr;
    QSplitter* splitter_ = nullptr;
    QSlider* slider_ = nullptr;
    QSpinBox* spinBox_ = nullptr;
    QLabel* countLabel_ = nullptr;
    QToolButton* prevButton_ = nullptr;
    QToolButton* nextButton_ = nullptr;
    QFrame* notice_ = nullptr;
    QLabel* noticeLabel_ = nullptr;

    QLabel* fileLabel_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    QLabel* intrinsicsLabel_ = nullptr;
    QLabel* renderLabel_ = nullptr;
    QLabel* hoverLabel_ = nullptr;
    QLabel* warningLabel_ = nullptr;

    QAction* infoAction_ = nullptr;
    QAction* cameraAction_ = nullptr;
    QAction* prevAction_ = nullptr;
    QAction* nextAction_ = nullptr;
    QAction* firstAction_ = nullptr;
    QAction* lastAction_ = nullptr;
    QAction* resetViewAction_ = nullptr;
};

} // namespace tofmpi::gui
