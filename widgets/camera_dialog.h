#pragma once
/// @file camera_dialog.h
/// Camera intrinsics as GUI input: fx, fy, cx, cy, distortion, depth kind, or a named preset.
/// The result is a CameraModel with source User that MainWindow re-opens the recording with
/// (and, when asked, saves as the recording's .camera.json sidecar).

#include "geometry/camera.h"

#include <QDialog>

#include <array>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace tofmpi::gui {

class CameraDialog : public QDialog {
    Q_OBJECT
public:
    /// `current` fills the fields; `sidecarPath` is shown next to the "save" option.
    CameraDialog(const CameraModel& current, const QString& sidecarPath, QWidget* parent = nullptr);

    /// The edited camera (size of `current`, source User).
    CameraModel camera() const;
    /// Whether the user asked to save the camera as the recording's sidecar.
    bool saveAsSidecar() const;

    /// For tests and scripting: set the fields as a user would.
    void setIntrinsics(double fx, double fy, double cx, double cy);
    void setDepthKind(DepthKind kind);
    void setSaveAsSidecar(bool save);
    /// Fills the fields from a preset (scaled to the recording size); false if unknown.
    bool applyPreset(const QString& name);

private:
    void fill(const CameraModel& c);
    void updateDistortionFields();

    CameraModel base_;
    QComboBox* preset_ = nullptr;
    QDoubleSpinBox *fx_ = nullptr, *fy_ = nullptr, *cx_ = nullptr, *cy_ = nullptr;
    QComboBox* depthKind_ = nullptr;
    QComboBox* model_ = nullptr;
    std::array<QDoubleSpinBox*, 8> coeffs_{};
    QCheckBox* undistort_ = nullptr;
    QCheckBox* save_ = nullptr;
};

} // namespace tofmpi::gui
