#pragma once
/// @file parameter_panel.h
/// The studio's ground-truth parameter panel: preset and mode, loose and tight threshold (mm)
/// and angle (deg) as sliders with spin boxes, the floor axis as the camera's pitch, RANSAC
/// iterations and seed; buttons to copy the previous frame's parameters, apply them to the
/// following frames and go back to the defaults; and the numbers of the latest result with a
/// busy indicator while the worker computes.
///
/// Every change emits previewRequested() (live preview; slider drags emit on each step and the
/// worker coalesces them). The end of an edit - slider released, spin box value committed,
/// combo changed - emits editFinished() once, which the window turns into an undoable command.

#include "groundtruth/params.h"
#include "review/project.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QSpinBox;

namespace tofmpi::gui {

class ResultView;
class SliderSpin;

class ParameterPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParameterPanel(QWidget* parent = nullptr);

    /// Shows `params` without emitting anything; `own` says whether the frame has its own
    /// parameters (otherwise the project's defaults are shown).
    void setParams(const tofmpi::GroundTruthParams& params, bool own);
    /// The parameters the controls show.
    tofmpi::GroundTruthParams params() const;
    /// The recording's floor axis when known (estimated or cached in the project): what "The
    /// recording's" axis source stands for. Unknown, choosing it asks for it
    /// (recordingAxisRequested) and keeps the source shown until then.
    void setRecordingAxis(const std::optional<Eigen::Vector3d>& axis);
    const std::optional<Eigen::Vector3d>& recordingAxis() const { return recordingAxis_; }
    /// Selects "The recording's" axis (known by now) as an edit of the frame.
    void useRecordingAxis();

    /// Shows the numbers of a result (or its error when !summary.valid).
    void setResult(const tofmpi::ResultSummary& summary, double latencyMs);
    void clearResult();
    void setBusy(bool busy);
    bool isBusy() const { return busy_; }
    /// Text of the result box (for the tests).
    QString resultText() const;

    /// Test access to the controls.
    QDoubleSpinBox* looseThresholdSpin() const;
    QSlider* looseThresholdSlider() const;
    QDoubleSpinBox* tightThresholdSpin() const;
    QSlider* tightThresholdSlider() const;
    QDoubleSpinBox* looseAngleSpin() const;
    QDoubleSpinBox* tightAngleSpin() const;
    QDoubleSpinBox* pitchSpin() const { return pitch_; }
    QDoubleSpinBox* rollSpin() const { return roll_; }
    QComboBox* axisSourceCombo() const { return axisSource_; }
    QDoubleSpinBox* iterationsSpin() const;
    QSpinBox* seedSpin() const { return seed_; }
    QComboBox* presetCombo() const { return preset_; }
    QComboBox* modeCombo() const { return mode_; }

    /// The camera pitch (deg) of a floor axis (see tofmpi::pitchRollOfAxis).
    static double pitchOfAxis(const Eigen::Vector3d& axis);

Q_SIGNALS:
    void previewRequested(const tofmpi::GroundTruthParams& params);
    void editFinished(const tofmpi::GroundTruthParams& params);
    void copyFromPreviousRequested();
    void applyToFollowingRequested();
    void resetToDefaultsRequested();
    void makeDefaultsRequested();
    /// "The recording's" axis was chosen while it is not known: estimate it.
    void recordingAxisRequested();

private:
    void changed(bool finished);
    void showAxis(double pitchDeg, double rollDeg);
    void applyPreset(int index);

    QComboBox* preset_ = nullptr;
    QComboBox* mode_ = nullptr;
    SliderSpin* looseThreshold_ = nullptr;
    SliderSpin* looseAngle_ = nullptr;
    SliderSpin* tightThreshold_ = nullptr;
    SliderSpin* tightAngle_ = nullptr;
    QComboBox* axisSource_ = nullptr;
    QDoubleSpinBox* pitch_ = nullptr;
    QDoubleSpinBox* roll_ = nullptr;
    SliderSpin* iterations_ = nullptr;
    QSpinBox* seed_ = nullptr;
    QLabel* ownLabel_ = nullptr;
    ResultView* result_ = nullptr;
    QProgressBar* busyBar_ = nullptr;
    QLabel* busyLabel_ = nullptr;
    tofmpi::GroundTruthParams shown_; ///< fields without a control are kept from here
    std::optional<Eigen::Vector3d> recordingAxis_;
    bool updating_ = false;
    bool busy_ = false;
};

} // namespace tofmpi::gui
