#pragma once
/// @file main_window.h
/// tofmpi-studio's main window, the curator's review studio:
///  - centre: the 2D panel (raw depth beside the ground truth or the difference image, with
///    overlays) and the 3D panel (raw / ground-truth clouds, planes, inlier classes);
///  - left dock: the frame browser (status per frame, filter, counts, next pending);
///  - right dock: the ground-truth parameters with the live result;
///  - bottom: the frame slider; status bar: file, frame, intrinsics, timings, hovered value.
/// The ground truth is recomputed on a worker thread (GroundTruthWorker) whenever a parameter
/// or the frame changes. Decisions (A accept, R reject, F flag, N note) and parameter edits go
/// through a QUndoStack into the review project (tofmpi::ReviewProject), which saves each one
/// at once. Recent files and the window layout are kept in QSettings.

#include "review_commands.h"

#include "groundtruth/groundtruth.h"
#include "io/frame.h"
#include "io/recording.h"

#include <opencv2/core/mat.hpp>
#include "review/project.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QString>

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>

class QAction;
class QFrame;
class QLabel;
class QMenu;
class QSlider;
class QSpinBox;
class QSplitter;
class QTimer;
class QToolButton;
class QUndoStack;

namespace tofmpi::gui {

class CloudPanel;
class CloudView;
class DepthPanel;
class DepthView;
class FrameBrowser;
class GroundTruthWorker;
class ModelBar;
class ModelRunner;
struct ModelOutcome;
class Filmstrip;
class OverviewChart;
class ParameterPanel;
class QualityScanner;
class ModelScanner;
class HintsDialog;
class TrainDialog;
struct GtOutcome;
struct GtDisplay;

class MainWindow : public QMainWindow, public ReviewTarget {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a recording and its review project (`projectPath`, default
    /// `<recording>.tofmpi.json`, created when missing) and shows the frame where the review
    /// left off. On failure the current recording (if any) stays open, false is returned and
    /// the message (naming the file) goes to *error when given, otherwise to a message box. A
    /// project that cannot be read is reported and left untouched; the recording is then
    /// shown without review (decisions disabled). Never throws.
    bool openRecording(const QString& path, QString* error = nullptr);
    /// Same, with explicit open options (format, size, intrinsics, depth kind).
    bool openRecording(const QString& path, const tofmpi::OpenOptions& options,
                       QString* error = nullptr, const QString& projectPath = {});
    /// Re-opens the current recording with user intrinsics (source User), keeping the frame
    /// and the 3D view; with `saveSidecar` also writes them as the recording's .camera.json.
    bool applyCamera(const tofmpi::CameraModel& camera, bool saveSidecar, QString* error = nullptr);
    const tofmpi::OpenOptions& openOptions() const { return options_; }
    /// Picks one of several depth topics of a ROS recording (the labels shown), or returns -1 to
    /// cancel the opening. Default: a dialog; tests set their own.
    using TopicChooser = std::function<int(const QString& path, const QStringList& labels)>;
    void setTopicChooser(TopicChooser chooser) { topicChooser_ = std::move(chooser); }
    /// Saves the project and closes the recording.
    void closeRecording();

    // Views and controls (also for the tests).
    DepthPanel* depthPanel() const { return depthPanel_; }
    DepthView* depthView() const;
    CloudView* cloudView() const;
    CloudPanel* cloudPanel() const { return cloudPanel_; }
    ParameterPanel* parameterPanel() const { return paramPanel_; }
    FrameBrowser* frameBrowser() const { return browser_; }
    GroundTruthWorker* worker() const { return worker_; }
    QUndoStack* undoStack() const { return undo_; }
    QSlider* frameSlider() const { return slider_; }
    QSpinBox* frameSpinBox() const { return spinBox_; }
    QSplitter* splitter() const { return splitter_; }

    bool hasRecording() const { return bool(recording_); }
    const tofmpi::Recording* recording() const { return recording_.get(); }
    QString recordingPath() const { return path_; }
    int frameCount() const;
    int currentFrame() const { return current_; }
    const tofmpi::Frame* frame() const { return frame_.get(); }
    /// The review project, or nullptr (no recording, or its project could not be read).
    const tofmpi::ReviewProject* project() const { return project_.get(); }
    /// Why the review project could not be opened (empty when it was).
    QString projectError() const { return projectError_; }
    /// The ground truth shown (of the current frame and parameters), or nullptr.
    const tofmpi::GroundTruthResult* result() const { return shownResult_.get(); }
    /// The parameters the current frame is previewed with.
    const tofmpi::GroundTruthParams& previewParams() const { return previewParams_; }

    /// Loads a correction model (tofmpi model or TorchScript) and runs it on the shown frame;
    /// false with the message in *error (or a notice) when it cannot be loaded.
    bool loadModel(const QString& path, QString* error = nullptr);
    ModelRunner* modelRunner() const { return model_; }
    /// Model > Compare with another model: with two models loaded, the 2D views show the active
    /// model A | model B (`path`) | A - B and the 3D view A's and B's clouds beside the raw one,
    /// the cameras linked; both run on every frame shown. "" ends it; false (nothing changes)
    /// when `path` is not a loaded model other than the active one.
    bool setCompareModel(const QString& path);
    QString compareModel() const { return comparePath_; }
    /// Model B's correction of the shown frame (empty until it ran).
    const cv::Mat& compared() const { return compared_; }
    /// Model > Fast inference (bf16): every model that can runs in bfloat16 (remembered); the
    /// corrections shown are computed again; a notice names the models that stay in float.
    void setFastInference(bool bf16);
    ModelBar* modelBar() const { return modelBar_; }
    /// The training dialog, once shown (nullptr before).
    TrainDialog* trainDialog() const { return trainDialog_; }
    /// A training run of the dialog is in progress.
    bool trainingRunning() const;
    /// The model's output for the shown frame (CV_32FC1 mm), empty until it arrived.
    const cv::Mat& corrected() const { return corrected_; }

    /// Milliseconds from the last parameter change to both views showing its ground truth
    /// (3D rendered), and from the last frame step to both views showing the new frame.
    double lastPreviewLatencyMs() const { return previewLatencyMs_; }
    double lastStepLatencyMs() const { return stepLatencyMs_; }

    QString noticeText() const;
    QString statusWarning() const;
    QString hoverText() const;
    /// The text of the keyboard help (all shortcuts of the window's actions).
    QString shortcutsText() const;
    /// Automatic step to the next frame after a decision (Review > Advance after decision).
    bool advanceAfterDecision() const;
    void setAdvanceAfterDecision(bool on);

    // ReviewTarget
    bool applyDecision(int frame, tofmpi::FrameStatus status, const std::string& note,
                       const std::string& action) override;
    bool applyParams(const std::vector<int>& frames,
                     const std::optional<tofmpi::GroundTruthParams>& params,
                     const std::string& action, int focus) override;
    bool applyDefaults(const tofmpi::GroundTruthParams& params) override;
    bool applyStatuses(const std::vector<int>& frames, tofmpi::FrameStatus status, const std::string& action,
                       const std::string& note) override;

    // Triage (main_window_triage.cpp).
    QualityScanner* qualityScanner() const { return scanner_; }
    OverviewChart* overview() const { return overview_; }
    Filmstrip* filmstrip() const { return filmstrip_; }
    /// Starts the quality scan of the frames whose summary is missing or stale (all with
    /// `all`); a running scan is replaced. Runs by itself when a project opens and after
    /// parameter changes, unless setAutoScan(false).
    void startQualityScan(bool all = false);
    void cancelQualityScan();
    bool autoScan() const { return autoScan_; }
    void setAutoScan(bool on) { autoScan_ = on; }
    /// The model scan: the active model's error against the ground truth of the frames that
    /// have none for it (or one of other parameters; all with `all`), for the table's Model
    /// column. Runs by itself when a model is loaded or made active and after parameter
    /// changes, unless setAutoScan(false).
    ModelScanner* modelScanner() const { return modelScanner_; }
    void startModelScan(bool all = false);
    void cancelModelScan();
    /// ModelRunner::modelKey of the active model ("" none): what the Model column shows.
    const std::string& activeModelKey() const { return modelKey_; }
    /// Apply to pending: sets the pending frames matching `rule` to `status` as one undoable
    /// step, recorded as one audit-trail entry naming the rule. With `confirm`, asks first,
    /// naming the count. Returns the number of frames decided (0: none matched, the rule is
    /// invalid, the user said no, or the save failed; a notice says which).
    int applyRuleToPending(const QString& rule, tofmpi::FrameStatus status, bool confirm = true);

public Q_SLOTS:
    void showFrame(int index);
    void nextFrame();
    void previousFrame();
    void firstFrame();
    void lastFrame();
    void nextPending();
    void accept();
    void reject();
    /// Flags the frame, asking for an optional note.
    void flag();
    /// Flags the frame with `note` (no dialog).
    void flagWithNote(const QString& note);
    /// Edits the note of the frame, keeping its status.
    void editNote();
    void copyFromPrevious();
    void applyToFollowing();
    void resetToDefaults();
    /// Makes the previewed parameters the project's defaults (undoable).
    void makeDefaults();
    /// The recording's floor axis for "The recording's" axis source: the one cached in the
    /// review project, or estimated now from up to 24 of its frames (and cached); the current
    /// frame then uses it (an undoable edit). A recording without any floor says so instead.
    void useRecordingAxis();
    void chooseRecording();
    void showRecordingInfo();
    void editCamera();
    void showShortcuts();
    /// Help > Getting started: the hints for a new curator (not modal).
    void showHints();
    /// Shows the hints unless the user unticked "Show these hints at start".
    void showHintsIfFirstStart();
    /// Model > Load model...: asks for a model file.
    void chooseModel();
    /// Model > Run on this frame (M).
    void runModel();
    /// Model > Train on accepted frames...: shows the training dialog for the review project
    /// (a run in progress goes on; the model it writes is loaded into the model list).
    void showTrainDialog();
    void showNotice(const QString& text);
    void hideNotice();

Q_SIGNALS:
    void recordingOpened(const QString& path);
    void frameShown(int index);
    /// The ground truth of the current frame is in both views (after the 3D render).
    void groundTruthShown(int index, double latencyMs);
    /// A frame step finished: both views show the new frame (after the 3D render).
    void stepShown(int index, double latencyMs);
    /// A decision or parameter edit was saved.
    void projectSaved();
    /// The model's corrected depth of the shown frame is in the 2D view.
    void correctedShown(int index, double ms);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    /// The window's shortcuts also when no shortcut fired (no active window).
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    /// A frame of the recording that the review project covers.
    bool reviewed(int frame) const { return project_ && frame >= 0 && frame < project_->frameCount(); }
    void createActions();
    QWidget* createFrameControls();
    void updateControls();
    void updateStatus();
    void setStatusWarning(const QString& text);
    bool open(const QString& path, const tofmpi::OpenOptions& options, QString* error,
              bool keepView, const QString& projectPath);
    void openProject(const QString& projectPath);
    /// The depth topic to open a ROS recording with: the project's, or the user's choice among
    /// several; false when the user cancelled.
    bool chooseTopic(const QString& path, const QString& projectPath, tofmpi::OpenOptions& options);
    void reportError(const QString& title, const QString& message, QString* error);
    void decide(tofmpi::FrameStatus status, const QString& note, bool keepNote);
    void pushParams(std::vector<int> frames, std::optional<tofmpi::GroundTruthParams> params,
                    const std::string& action, const QString& text);
    void requestPreview(const tofmpi::GroundTruthParams& params);
    void onWorkerFinished(const GtOutcome& outcome);
    void showResult(std::shared_ptr<const tofmpi::GroundTruthResult> result,
                    std::shared_ptr<const GtDisplay> display);
    void showFailure(const QString& message);
    void onRendered();
    /// afterStep_, cleared.
    std::function<void()> takeAfterStep();
    void scheduleProjectSave();
    void saveProjectNow();
    void onFrameScanned(int frame, const tofmpi::ResultSummary& summary);
    void onModelMeasured(int frame, const tofmpi::ModelError& error);
    /// The Model column follows the active model (and the model scan starts for it).
    void updateModelColumn();
    /// A quality scan after parameter edits (coalesced, when auto-scan is on).
    void scheduleQualityScan();
    void setupTriage();
    void addRecentFile(const QString& path);
    void updateRecentMenu();
    void restoreLayout();
    /// View > Fit the 2D and 3D views to the image (on by default; a drag of the divider turns
    /// it off, remembered).
    void setFitViews(bool on);
    void fitViewsToImage();
    void saveLayout();

    std::shared_ptr<tofmpi::Recording> recording_; // shared with the background scan and the filmstrip
    tofmpi::OpenOptions options_;
    TopicChooser topicChooser_;
    std::shared_ptr<const tofmpi::Frame> frame_;
    std::unique_ptr<tofmpi::ReviewProject> project_;
    QString path_;
    QString projectError_, projectNote_;
    int current_ = -1;

    GroundTruthWorker* worker_ = nullptr;
    QualityScanner* scanner_ = nullptr;
    ModelScanner* modelScanner_ = nullptr;
    std::string modelKey_;
    OverviewChart* overview_ = nullptr;
    Filmstrip* filmstrip_ = nullptr;
    QTimer* scanTimer_ = nullptr;    ///< starts the scan after parameter edits settle
    QTimer* browserTimer_ = nullptr; ///< refreshes the table while the scan fills it
    bool autoScan_ = true;
    ModelRunner* model_ = nullptr;
    ModelBar* modelBar_ = nullptr;
    QPointer<HintsDialog> hints_; ///< Help > Getting started, while it is open
    cv::Mat corrected_;
    struct ModelCacheEntry {
        QString key; ///< "model|frame"
        cv::Mat corrected;
        std::shared_ptr<const tofmpi::PointCloud> cloud;
    };
    std::deque<ModelCacheEntry> modelCache_; ///< per frame and model, most recent first
    void showCorrected(const cv::Mat& corrected, const std::shared_ptr<const tofmpi::PointCloud>& cloud);
    void clearCorrected();
    QAction* autoModelAction_ = nullptr;
    QAction* fastModelAction_ = nullptr;
    QString comparePath_; ///< model B of the comparison ("" when not comparing)
    cv::Mat compared_;
    void chooseCompareModel();
    void showCompared(const cv::Mat& corrected, const std::shared_ptr<const tofmpi::PointCloud>& cloud);
    void onModelFinished(const ModelOutcome& outcome);
    void requestModel();
    tofmpi::GroundTruthParams previewParams_;
    std::shared_ptr<const tofmpi::GroundTruthResult> shownResult_;
    struct CacheEntry {
        int frame;
        QByteArray params;
        std::shared_ptr<const tofmpi::GroundTruthResult> result;
        std::shared_ptr<const GtDisplay> display;
    };
    std::deque<CacheEntry> cache_;
    // Latency measurement: set when a change is made, read when the 3D view has rendered it.
    std::optional<std::chrono::steady_clock::time_point> previewStart_, stepStart_;
    bool previewDrawn_ = false, stepDrawn_ = false;
    /// What waits for a step's render: showing a cached ground truth, or requesting one.
    std::function<void()> afterStep_;
    double previewLatencyMs_ = 0, stepLatencyMs_ = 0;

    QUndoStack* undo_ = nullptr;
    DepthPanel* depthPanel_ = nullptr;
    CloudPanel* cloudPanel_ = nullptr;
    ParameterPanel* paramPanel_ = nullptr;
    FrameBrowser* browser_ = nullptr;
    QSplitter* splitter_ = nullptr;
    QSlider* slider_ = nullptr;
    QSpinBox* spinBox_ = nullptr;
    QLabel* countLabel_ = nullptr;
    QLabel* statusBadge_ = nullptr;
    QToolButton* prevButton_ = nullptr;
    QToolButton* nextButton_ = nullptr;
    QFrame* notice_ = nullptr;
    QLabel* noticeLabel_ = nullptr;
    QTimer* saveTimer_ = nullptr;

    QLabel* fileLabel_ = nullptr;
    QLabel* frameLabel_ = nullptr;
    QLabel* intrinsicsLabel_ = nullptr;
    QLabel* renderLabel_ = nullptr;
    QLabel* hoverLabel_ = nullptr;
    QLabel* warningLabel_ = nullptr;

    QMenu* recentMenu_ = nullptr;
    QList<QAction*> recordingActions_; ///< enabled with a recording
    TrainDialog* trainDialog_ = nullptr;
    QList<QAction*> reviewActions_;    ///< enabled with a project
    QAction* advanceAction_ = nullptr;
    QAction* fitAction_ = nullptr;
    bool fitViews_ = true;
};

} // namespace tofmpi::gui
