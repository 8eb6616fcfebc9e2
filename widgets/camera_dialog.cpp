#include "camera_dialog.h"

#include "geometry/presets.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

namespace tofmpi::gui {

namespace {
const char* const kCoeffNames[8] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};

QDoubleSpinBox* pixelBox(QWidget* parent, double min, double max)
{
    auto* b = new QDoubleSpinBox(parent);
    b->setRange(min, max);
    b->setDecimals(6);
    b->setSuffix(QObject::tr(" px"));
    b->setKeyboardTracking(false);
    return b;
}
} // namespace

CameraDialog::CameraDialog(const CameraModel& current, const QString& sidecarPath, QWidget* parent)
    : QDialog(parent), base_(current)
{
    setWindowTitle(tr("Camera intrinsics"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    preset_ = new QComboBox(this);
    preset_->addItem(tr("(edit values)"), QString());
    for (const auto& p : cameraPresets())
        preset_->addItem(QString::fromStdString(p.name + " - " + p.description),
                         QString::fromStdString(p.name));
    connect(preset_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
        applyPreset(preset_->itemData(i).toString());
    });
    form->addRow(tr("Preset"), preset_);
    fx_ = pixelBox(this, 0.01, 1e6);
    fy_ = pixelBox(this, 0.01, 1e6);
    cx_ = pixelBox(this, -1e5, 1e5);
    cy_ = pixelBox(this, -1e5, 1e5);
    form->addRow(tr("Focal length fx"), fx_);
    form->addRow(tr("Focal length fy"), fy_);
    form->addRow(tr("Principal point cx"), cx_);
    form->addRow(tr("Principal point cy"), cy_);
    depthKind_ = new QComboBox(this);
    depthKind_->addItem(tr("Z (along the optical axis)"), int(DepthKind::Z));
    depthKind_->addItem(tr("Radial (along the pixel ray)"), int(DepthKind::Radial));
    form->addRow(tr("Depth measures"), depthKind_);
    layout->addLayout(form);

    auto* dist = new QGroupBox(tr("Lens distortion"), this);
    auto* grid = new QGridLayout(dist);
    model_ = new QComboBox(dist);
    model_->addItem(tr("None"), int(DistortionModel::None));
    model_->addItem(tr("Brown-Conrady (k1 k2 p1 p2 k3)"), int(DistortionModel::BrownConrady));
    model_->addItem(tr("Rational (k1-k6, p1 p2)"), int(DistortionModel::Rational));
    grid->addWidget(model_, 0, 0, 1, 4);
    for (int i = 0; i < 8; ++i) {
        coeffs_[std::size_t(i)] = new QDoubleSpinBox(dist);
        coeffs_[std::size_t(i)]->setRange(-100, 100);
        coeffs_[std::size_t(i)]->setDecimals(7);
        grid->addWidget(new QLabel(QString::fromLatin1(kCoeffNames[i]), dist), 1 + i / 2, (i % 2) * 2);
        grid->addWidget(coeffs_[std::size_t(i)], 1 + i / 2, (i % 2) * 2 + 1);
    }
    undistort_ = new QCheckBox(tr("Undistort when back-projecting (off: coefficients are metadata, "
                                  "the depth is already undistorted)"),
                               dist);
    grid->addWidget(undistort_, 5, 0, 1, 4);
    connect(model_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &CameraDialog::updateDistortionFields);
    layout->addWidget(dist);

    save_ = new QCheckBox(tr("Save as the recording's sidecar (%1)").arg(sidecarPath), this);
    save_->setEnabled(!sidecarPath.isEmpty());
    layout->addWidget(save_);
    auto* source = new QLabel(tr("Current source: %1 (%2)")
                                  .arg(QString::fromStdString(intrinsicsSourceName(current.source)),
                                       QString::fromStdString(current.sourceDetail)),
                              this);
    source->setWordWrap(true);
    layout->addWidget(source);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    fill(current);
}

void CameraDialog::fill(const CameraModel& c)
{
    fx_->setValue(c.K.fx);
    fy_->setValue(c.K.fy);
    cx_->setValue(c.K.cx);
    cy_->setValue(c.K.cy);
    setDepthKind(c.depthKind);
    model_->setCurrentIndex(model_->findData(int(c.distortion.model)));
    for (int i = 0; i < 8; ++i)
        coeffs_[std::size_t(i)]->setValue(c.distortion.coeffs[std::size_t(i)]);
    undistort_->setChecked(c.undistort);
    updateDistortionFields();
}

void CameraDialog::updateDistortionFields()
{
    const auto m = DistortionModel(model_->currentData().toInt());
    const int used = m == DistortionModel::Rational ? 8 : m == DistortionModel::BrownConrady ? 5 : 0;
    for (int i = 0; i < 8; ++i)
        coeffs_[std::size_t(i)]->setEnabled(i < used);
    undistort_->setEnabled(used > 0);
}

CameraModel CameraDialog::camera() const
{
    CameraModel c = base_;
    c.K = {fx_->value(), fy_->value(), cx_->value(), cy_->value()};
    c.depthKind = DepthKind(depthKind_->currentData().toInt());
    c.distortion.model = DistortionModel(model_->currentData().toInt());
    const int used = c.distortion.model == DistortionModel::Rational       ? 8
                     : c.distortion.model == DistortionModel::BrownConrady ? 5
                                                                           : 0;
    for (int i = 0; i < 8; ++i)
        c.distortion.coeffs[std::size_t(i)] = i < used ? coeffs_[std::size_t(i)]->value() : 0.0;
    c.undistort = undistort_->isChecked();
    c.source = IntrinsicsSource::User;
    c.sourceDetail = "set in the studio";
    return c;
}

bool CameraDialog::saveAsSidecar() const { return save_->isChecked(); }

void CameraDialog::setIntrinsics(double fx, double fy, double cx, double cy)
{
    fx_->setValue(fx);
    fy_->setValue(fy);
    cx_->setValue(cx);
    cy_->setValue(cy);
}

void CameraDialog::setDepthKind(DepthKind kind)
{
    depthKind_->setCurrentIndex(depthKind_->findData(int(kind)));
}

void CameraDialog::setSaveAsSidecar(bool save) { save_->setChecked(save); }

bool CameraDialog::applyPreset(const QString& name)
{
    for (const auto& p : cameraPresets())
        if (QString::fromStdString(p.name) == name) {
            CameraModel c = p.camera.scaledTo(base_.width, base_.height);
            c.width = base_.width;
            c.height = base_.height;
            fill(c);
            return true;
        }
    return false;
}

} // namespace tofmpi::gui
