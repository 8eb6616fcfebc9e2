#include "parameter_panel.h"

#include "groundtruth/floor_axis.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QRandomGenerator>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tofmpi::gui {

/// A slider and a spin box showing one value; the slider is linear or logarithmic.
class SliderSpin : public QWidget {
    Q_OBJECT
public:
    SliderSpin(double min, double max, double step, int decimals, const QString& suffix, bool log,
               QWidget* parent)
        : QWidget(parent), min_(min), max_(max), log_(log)
    {
        auto* row = new QHBoxLayout(this);
        row->setContentsMargins(0, 0, 0, 0);
        slider_ = new QSlider(Qt::Horizontal, this);
        slider_->setRange(0, kSteps);
        slider_->setPageStep(kSteps / 20);
        spin_ = new QDoubleSpinBox(this);
        spin_->setRange(min, max);
        spin_->setSingleStep(step);
        spin_->setDecimals(decimals);
        spin_->setSuffix(suffix);
        spin_->setKeyboardTracking(false);
        spin_->setMinimumWidth(92);
        row->addWidget(slider_, 1);
        row->addWidget(spin_);
        connect(slider_, &QSlider::valueChanged, this, [this](int s) {
            if (updating_)
                return;
            setSpin(fromSlider(s));
            Q_EMIT valueChanged(spin_->value(), !slider_->isSliderDown());
        });
        connect(slider_, &QSlider::sliderPressed, this, [this] { pressValue_ = spin_->value(); });
        connect(slider_, &QSlider::sliderReleased, this, [this] {
            // Back where it was (or a click on the handle): a preview of that value, no edit.
            Q_EMIT valueChanged(spin_->value(), spin_->value() != pressValue_);
        });
        connect(spin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
            if (updating_)
                return;
            setSliderFor(v);
            Q_EMIT valueChanged(v, true);
        });
    }
    double value() const { return spin_->value(); }
    void setValue(double v)
    {
        setSpin(v);
        setSliderFor(v);
    }
    QSlider* slider() const { return slider_; }
    QDoubleSpinBox* spin() const { return spin_; }

Q_SIGNALS:
    void valueChanged(double value, bool finished);

private:
    static constexpr int kSteps = 1000;
    double fromSlider(int s) const
    {
        const double t = double(s) / kSteps;
        return log_ ? min_ * std::exp(t * std::log(max_ / min_)) : min_ + t * (max_ - min_);
    }
    int toSlider(double v) const
    {
        v = std::clamp(v, min_, max_);
        const double t = log_ ? std::log(v / min_) / std::log(max_ / min_) : (v - min_) / (max_ - min_);
        return int(std::lround(t * kSteps));
    }
    void setSpin(double v)
    {
        updating_ = true;
        spin_->setValue(v);
        updating_ = false;
    }
    void setSliderFor(double v)
    {
        updating_ = true;
        slider_->setValue(toSlider(v));
        updating_ = false;
    }
    QSlider* slider_ = nullptr;
    QDoubleSpinBox* spin_ = nullptr;
    double min_, max_;
    double pressValue_ = 0;
    bool log_;
    bool updating_ = false;
};

/// The result numbers as painted text: changing them repaints this widget only, without the
/// relayout of the whole panel that a QLabel's new text costs.
class ResultView : public QWidget {
public:
    explicit ResultView(QWidget* parent) : QWidget(parent)
    {
        setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
        setMinimumHeight(kRows * 17 + 6);
    }
    void setRows(std::vector<std::pair<QString, QString>> rows, QString error)
    {
        rows_ = std::move(rows);
        error_ = std::move(error);
        update();
    }
    QString text() const
    {
        if (!error_.isEmpty())
            return error_;
        QStringList lines;
        for (const auto& [name, value] : rows_)
            lines << name + QStringLiteral(": ") + value;
        return lines.join(QLatin1Char('\n'));
    }
    QSize sizeHint() const override { return {260, kRows * 17 + 6}; }

protected:
    void paintEvent(QPaintEvent*) override
    {
        QPainter p(this);
        const int line = fontMetrics().height() + 2;
        if (!error_.isEmpty()) {
            p.setPen(QColor(192, 57, 43));
            p.drawText(rect().adjusted(2, 2, -2, -2), Qt::TextWordWrap | Qt::AlignTop, error_);
            return;
        }
        int y = 2;
        for (const auto& [name, value] : rows_) {
            const QRect r(2, y, width() - 4, line);
            p.setPen(palette().color(QPalette::WindowText));
            p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, name);
            p.drawText(r, Qt::AlignRight | Qt::AlignVCenter, value);
            y += line;
        }
    }

private:
    static constexpr int kRows = 12;
    std::vector<std::pair<QString, QString>> rows_;
    QString error_;
};

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    auto* fitBox = new QGroupBox(tr("Ground-truth parameters"), this);
    auto* form = new QFormLayout(fitBox);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    preset_ = new QComboBox(fitBox);
    for (const auto& name : tofmpi::groundTruthPresetNames())
        preset_->addItem(QString::fromStdString(name));
    preset_->addItem(tr("custom"));
    preset_->setToolTip(tr("paper: the paper's numbers (cm) with the robust engine; reference: "
                           "what the public reference code runs. The camera pitch is kept."));
    mode_ = new QComboBox(fitBox);
    for (const auto m : {tofmpi::GtMode::Robust, tofmpi::GtMode::Plain, tofmpi::GtMode::Reference, tofmpi::GtMode::Physical})
        mode_->addItem(QString::fromStdString(tofmpi::gtModeName(m)), int(m));
    mode_->setToolTip(tr("robust: MPI-aware refinement; plain: the method as the paper writes "
                         "it; reference: PCL, as the reference code"));
    const QString mm = tr(" mm"), deg = tr(" \u00b0");
    looseThreshold_ = new SliderSpin(0.5, 1000, 0.5, 1, mm, true, fitBox);
    looseAngle_ = new SliderSpin(0.5, 89.5, 0.5, 1, deg, false, fitBox);
    tightThreshold_ = new SliderSpin(0.5, 1000, 0.5, 1, mm, true, fitBox);
    tightAngle_ = new SliderSpin(0.5, 89.5, 0.5, 1, deg, false, fitBox);
    looseThreshold_->setToolTip(tr("Stage 1: points within this distance of the loose plane"));
    tightThreshold_->setToolTip(tr("Stage 2: points within this distance of the tight plane"));
    looseAngle_->setToolTip(tr("Stage 1: the plane normal within this angle of the floor axis"));
    tightAngle_->setToolTip(tr("Stage 2: the plane normal within this angle of the floor axis"));
    axisSource_ = new QComboBox(fitBox);
    axisSource_->addItem(tr("Auto (from the frame)"), int(tofmpi::AxisSource::Auto));
    axisSource_->addItem(tr("Camera pitch and roll"), int(tofmpi::AxisSource::User));
    axisSource_->addItem(tr("Camera \u2212Y (reference code)"), int(tofmpi::AxisSource::Camera));
    axisSource_->addItem(tr("The recording's"), int(tofmpi::AxisSource::Recording));
    axisSource_->setToolTip(tr("Where the floor's normal comes from: estimated in each frame, the "
                               "camera's pitch and roll as you set them, the camera's \u2212Y, or "
                               "the recording's (one consensus of its frames, estimated once and "
                               "kept in the review project)"));
    auto angleSpin = [&](const QString& tip) {
        auto* s = new QDoubleSpinBox(fitBox);
        s->setRange(-85, 85);
        s->setDecimals(1);
        s->setSingleStep(1);
        s->setSuffix(deg);
        s->setKeyboardTracking(false);
        s->setToolTip(tip);
        return s;
    };
    pitch_ = angleSpin(tr("Camera pitch, down positive: editing it sets the floor axis yourself"));
    roll_ = angleSpin(tr("Camera roll, right side up positive: editing it sets the floor axis yourself"));
    iterations_ = new SliderSpin(1, 100000, 100, 0, QString(), true, fitBox);
    iterations_->setToolTip(tr("RANSAC hypotheses per stage at most (it stops earlier once the "
                               "success probability is reached)"));
    seed_ = new QSpinBox(fitBox);
    seed_->setRange(0, std::numeric_limits<int>::max());
    seed_->setKeyboardTracking(false);
    form->addRow(tr("Preset"), preset_);
    form->addRow(tr("Mode"), mode_);
    form->addRow(tr("Loose threshold"), looseThreshold_);
    form->addRow(tr("Loose angle"), looseAngle_);
    form->addRow(tr("Tight threshold"), tightThreshold_);
    form->addRow(tr("Tight angle"), tightAngle_);
    form->addRow(tr("Floor axis"), axisSource_);
    auto* pitchRoll = new QHBoxLayout;
    pitchRoll->setContentsMargins(0, 0, 0, 0);
    pitchRoll->addWidget(pitch_, 1);
    pitchRoll->addWidget(new QLabel(tr("roll"), fitBox));
    pitchRoll->addWidget(roll_, 1);
    form->addRow(tr("Camera pitch"), pitchRoll);
    form->addRow(tr("Iterations"), iterations_);
    auto* seedRow = new QHBoxLayout;
    seedRow->setContentsMargins(0, 0, 0, 0);
    auto* dice = new QToolButton(fitBox);
    dice->setText(tr("New"));
    dice->setToolTip(tr("Draw a new random seed (the result depends on it; it is saved with the frame)"));
    seedRow->addWidget(seed_, 1);
    seedRow->addWidget(dice);
    form->addRow(tr("Seed"), seedRow);
    connect(dice, &QToolButton::clicked, this, [this] {
        seed_->setValue(int(QRandomGenerator::global()->bounded(1, std::numeric_limits<int>::max())));
    });
    ownLabel_ = new QLabel(fitBox);
    ownLabel_->setStyleSheet(QStringLiteral("color: #888;"));
    form->addRow(ownLabel_);
    layout->addWidget(fitBox);

    auto* buttons = new QGridLayout;
    auto* copyPrev = new QPushButton(tr("Copy from previous"), this);
    copyPrev->setToolTip(tr("Use the parameters of the previous frame (P)"));
    auto* applyNext = new QPushButton(tr("Apply to following"), this);
    applyNext->setToolTip(tr("Give the following frames these parameters"));
    auto* defaults = new QPushButton(tr("Use defaults"), this);
    defaults->setToolTip(tr("Forget this frame's own parameters"));
    buttons->addWidget(copyPrev, 0, 0);
    buttons->addWidget(applyNext, 0, 1);
    auto* makeDefaults = new QPushButton(tr("Make defaults"), this);
    makeDefaults->setToolTip(tr("Make these the project's defaults, used by every frame "
                                "without its own parameters"));
    buttons->addWidget(defaults, 1, 0);
    buttons->addWidget(makeDefaults, 1, 1);
    connect(makeDefaults, &QPushButton::clicked, this, &ParameterPanel::makeDefaultsRequested);
    layout->addLayout(buttons);
    connect(copyPrev, &QPushButton::clicked, this, &ParameterPanel::copyFromPreviousRequested);
    connect(applyNext, &QPushButton::clicked, this, &ParameterPanel::applyToFollowingRequested);
    connect(defaults, &QPushButton::clicked, this, &ParameterPanel::resetToDefaultsRequested);

    auto* resultBox = new QGroupBox(tr("Result"), this);
    auto* resultLayout = new QVBoxLayout(resultBox);
    auto* busyRow = new QHBoxLayout;
    busyBar_ = new QProgressBar(resultBox);
    busyBar_->setRange(0, 1);
    busyBar_->setValue(1);
    busyBar_->setTextVisible(false);
    busyBar_->setMaximumHeight(10);
    busyLabel_ = new QLabel(tr("idle"), resultBox);
    busyLabel_->setFixedWidth(busyLabel_->fontMetrics().horizontalAdvance(tr("computing\u2026")) + 12);
    busyRow->addWidget(busyBar_, 1);
    busyRow->addWidget(busyLabel_);
    resultLayout->addLayout(busyRow);
    result_ = new ResultView(resultBox);
    resultLayout->addWidget(result_);
    layout->addWidget(resultBox);
    layout->addStretch(1);

    for (SliderSpin* s : {looseThreshold_, looseAngle_, tightThreshold_, tightAngle_})
        connect(s, &SliderSpin::valueChanged, this, [this](double, bool finished) { changed(finished); });
    // Editing the pitch or roll overrides the floor axis (starting from what is shown).
    for (QDoubleSpinBox* s : {pitch_, roll_})
        connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
            if (!updating_) {
                const QSignalBlocker block(axisSource_);
                axisSource_->setCurrentIndex(axisSource_->findData(int(tofmpi::AxisSource::User)));
            }
            changed(true);
        });
    connect(axisSource_, qOverload<int>(&QComboBox::activated), this, [this] {
        if (tofmpi::AxisSource(axisSource_->currentData().toInt()) == tofmpi::AxisSource::Recording &&
            !recordingAxis_ && shown_.axisSource != tofmpi::AxisSource::Recording) {
            // Not known yet: shown as it was until the window has estimated it.
            const QSignalBlocker block(axisSource_);
            axisSource_->setCurrentIndex(axisSource_->findData(int(shown_.axisSource)));
            Q_EMIT recordingAxisRequested();
            return;
        }
        changed(true);
    });
    connect(iterations_, &SliderSpin::valueChanged, this, [this](double, bool finished) { changed(finished); });
    connect(seed_, qOverload<int>(&QSpinBox::valueChanged), this, [this] { changed(true); });
    connect(mode_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { changed(true); });
    connect(preset_, qOverload<int>(&QComboBox::activated), this, &ParameterPanel::applyPreset);
    setParams(tofmpi::GroundTruthParams{}, false);
    clearResult();
    setMinimumWidth(340);
}

QDoubleSpinBox* ParameterPanel::looseThresholdSpin() const { return looseThreshold_->spin(); }
QSlider* ParameterPanel::looseThresholdSlider() const { return looseThreshold_->slider(); }
QDoubleSpinBox* ParameterPanel::tightThresholdSpin() const { return tightThreshold_->spin(); }
QSlider* ParameterPanel::tightThresholdSlider() const { return tightThreshold_->slider(); }
QDoubleSpinBox* ParameterPanel::looseAngleSpin() const { return looseAngle_->spin(); }
QDoubleSpinBox* ParameterPanel::tightAngleSpin() const { return tightAngle_->spin(); }
QDoubleSpinBox* ParameterPanel::iterationsSpin() const { return iterations_->spin(); }

double ParameterPanel::pitchOfAxis(const Eigen::Vector3d& axis)
{
    double pitch = 0, roll = 0;
    tofmpi::pitchRollOfAxis(axis, pitch, roll);
    return pitch;
}

void ParameterPanel::setRecordingAxis(const std::optional<Eigen::Vector3d>& axis)
{
    recordingAxis_ = axis;
}

void ParameterPanel::useRecordingAxis()
{
    if (!recordingAxis_)
        return;
    {
        const QSignalBlocker block(axisSource_);
        axisSource_->setCurrentIndex(axisSource_->findData(int(tofmpi::AxisSource::Recording)));
    }
    changed(true);
}

void ParameterPanel::showAxis(double pitchDeg, double rollDeg)
{
    const QSignalBlocker b1(pitch_), b2(roll_);
    pitch_->setValue(pitchDeg);
    roll_->setValue(rollDeg);
}

namespace {
/// The preset whose thresholds, angles, iterations and mode equal p's, or -1.
int matchingPreset(const tofmpi::GroundTruthParams& p)
{
    const auto names = tofmpi::groundTruthPresetNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
        const auto q = tofmpi::groundTruthPreset(names[i]);
        auto same = [](double a, double b) { return std::abs(a - b) < 1e-9; };
        if (same(p.looseThresholdM, q.looseThresholdM) && same(p.tightThresholdM, q.tightThresholdM) &&
            same(p.looseAngleDeg, q.looseAngleDeg) && same(p.tightAngleDeg, q.tightAngleDeg) &&
            p.maxIterations == q.maxIterations && p.mode == q.mode &&
            p.tightOnLooseInliers == q.tightOnLooseInliers && p.projection == q.projection)
            return int(i);
    }
    return -1;
}
} // namespace

void ParameterPanel::setParams(const tofmpi::GroundTruthParams& p, bool own)
{
    updating_ = true;
    shown_ = p;
    const QSignalBlocker b1(pitch_), b2(roll_), b3(seed_), b4(mode_), b5(axisSource_);
    looseThreshold_->setValue(p.looseThresholdM * 1000.0);
    looseAngle_->setValue(p.looseAngleDeg);
    tightThreshold_->setValue(p.tightThresholdM * 1000.0);
    tightAngle_->setValue(p.tightAngleDeg);
    axisSource_->setCurrentIndex(axisSource_->findData(int(p.axisSource)));
    double pitch = 0, roll = 0;
    tofmpi::pitchRollOfAxis(p.axis, pitch, roll);
    pitch_->setValue(pitch); // for auto: replaced by the frame's estimate when its result comes
    roll_->setValue(roll);
    iterations_->setValue(double(std::clamp(p.maxIterations, 1, 100000)));
    seed_->setValue(int(std::min<std::uint64_t>(p.seed, std::uint64_t(std::numeric_limits<int>::max()))));
    mode_->setCurrentIndex(mode_->findData(int(p.mode)));
    const int preset = matchingPreset(p);
    preset_->setCurrentIndex(preset >= 0 ? preset : preset_->count() - 1);
    ownLabel_->setText(own ? tr("This frame has its own parameters.")
                           : tr("This frame uses the project's defaults."));
    updating_ = false;
}

tofmpi::GroundTruthParams ParameterPanel::params() const
{
    tofmpi::GroundTruthParams p = shown_;
    p.looseThresholdM = looseThreshold_->value() / 1000.0;
    p.looseAngleDeg = looseAngle_->value();
    p.tightThresholdM = tightThreshold_->value() / 1000.0;
    p.tightAngleDeg = tightAngle_->value();
    p.axisSource = tofmpi::AxisSource(axisSource_->currentData().toInt());
    // Keep the exact axis unless the pitch or roll was edited (the spin boxes round to 0.1 deg).
    double shownPitch = 0, shownRoll = 0;
    tofmpi::pitchRollOfAxis(shown_.axis, shownPitch, shownRoll);
    if (p.axisSource == tofmpi::AxisSource::User &&
        (shown_.axisSource != tofmpi::AxisSource::User || std::abs(shownPitch - pitch_->value()) > 0.049 ||
         std::abs(shownRoll - roll_->value()) > 0.049))
        p.axis = tofmpi::axisFromPitchRoll(pitch_->value(), roll_->value());
    // The recording's axis as known now (a frame decided along an older estimate keeps its own).
    if (p.axisSource == tofmpi::AxisSource::Recording && recordingAxis_ &&
        shown_.axisSource != tofmpi::AxisSource::Recording)
        p.axis = *recordingAxis_;
    p.maxIterations = int(std::lround(iterations_->value()));
    if (std::uint64_t(seed_->value()) != std::min<std::uint64_t>(shown_.seed, std::uint64_t(std::numeric_limits<int>::max())))
        p.seed = std::uint64_t(seed_->value());
    const auto mode = tofmpi::GtMode(mode_->currentData().toInt());
    if (mode != shown_.mode)
        tofmpi::setGtMode(p, mode);
    return p;
}

void ParameterPanel::changed(bool finished)
{
    if (updating_)
        return;
    const tofmpi::GroundTruthParams p = params();
    {
        const int preset = matchingPreset(p);
        const QSignalBlocker block(preset_);
        preset_->setCurrentIndex(preset >= 0 ? preset : preset_->count() - 1);
    }
    Q_EMIT previewRequested(p);
    if (finished)
        Q_EMIT editFinished(p);
}

void ParameterPanel::applyPreset(int index)
{
    const auto names = tofmpi::groundTruthPresetNames();
    if (index < 0 || index >= int(names.size()))
        return;
    tofmpi::GroundTruthParams p = tofmpi::groundTruthPreset(names[std::size_t(index)]);
    const tofmpi::GroundTruthParams current = params();
    p.axis = current.axis; // the rig's axis is not part of a preset
    p.axisSource = current.axisSource;
    p.seed = current.seed;
    setParams(p, true);
    Q_EMIT previewRequested(p);
    Q_EMIT editFinished(p);
}

void ParameterPanel::setResult(const tofmpi::ResultSummary& s, double latencyMs)
{
    // An estimated axis shows as the pitch and roll it stands for (the start of an override).
    if (s.valid && !s.axisSource.empty() && params().axisSource != tofmpi::AxisSource::User)
        showAxis(s.axisPitchDeg, s.axisRollDeg);
    if (!s.valid) {
        result_->setRows({}, tr("No ground truth: %1").arg(QString::fromStdString(s.error)));
        return;
    }
    std::vector<std::pair<QString, QString>> rows = {
        {tr("Loose inliers"), QString::number(qulonglong(s.looseInliers))},
        {tr("Tight inliers"), QString::number(qulonglong(s.tightInliers))},
        {tr("Floor pixels"), QString::number(qulonglong(s.floorPixels))},
        {tr("Changed pixels"), QString::number(qulonglong(s.changedPixels))},
        {tr("Floor RMS raw"), tr("%1 mm").arg(s.floorRmsBeforeMm, 0, 'f', 2)},
        {tr("Floor RMS ground truth"), tr("%1 mm").arg(s.floorRmsAfterMm, 0, 'f', 2)},
        {tr("Fill rate"), tr("%1 %").arg(s.fillRate * 100.0, 0, 'f', 1)},
        {tr("Loose vs tight normal"), tr("%1\u00b0").arg(s.normalsAngleDeg, 0, 'f', 2)},
        {tr("Floor axis"), tr("%1: pitch %2\u00b0, roll %3\u00b0")
                               .arg(QString::fromStdString(s.axisSource))
                               .arg(s.axisPitchDeg, 0, 'f', 1)
                               .arg(s.axisRollDeg, 0, 'f', 1)},
        {tr("Camera above the floor"), tr("%1 m").arg(s.floorHeightM, 0, 'f', 3)},
        {tr("Engine"), tr("%1 ms").arg(s.ms, 0, 'f', 1)},
    };
    if (latencyMs > 0)
        rows.push_back({tr("Request to view"), tr("%1 ms").arg(latencyMs, 0, 'f', 1)});
    result_->setRows(std::move(rows), {});
}

void ParameterPanel::clearResult() { result_->setRows({}, tr("No result yet.")); }

QString ParameterPanel::resultText() const { return result_->text(); }

void ParameterPanel::setBusy(bool busy)
{
    // A still indicator: an animated one would repaint the window all the time, and with an
    // OpenGL view in it every repaint composes the whole window (slow on software OpenGL).
    busy_ = busy;
    busyBar_->setValue(busy ? 0 : 1);
    busyBar_->setStyleSheet(busy ? QStringLiteral("QProgressBar { background: #e8a33d; }") : QString());
    busyLabel_->setText(busy ? tr("computing\u2026") : tr("up to date"));
}

} // namespace tofmpi::gui

#include "parameter_panel.moc"
