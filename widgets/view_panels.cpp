#include "view_panels.h"

#include "flow_layout.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <opencv2/core.hpp>

namespace tofmpi::gui {

namespace {
/// a - b where both are valid (> 0), and the mask of those pixels.
void signedDifference(const cv::Mat& a, const cv::Mat& b, cv::Mat& diff, cv::Mat& valid)
{
    diff = cv::Mat(a.size(), CV_32FC1, cv::Scalar(0));
    valid = cv::Mat(a.size(), CV_8UC1, cv::Scalar(0));
    for (int v = 0; v < a.rows; ++v)
        for (int u = 0; u < a.cols; ++u) {
            const float x = a.at<float>(v, u), y = b.at<float>(v, u);
            if (x > 0 && y > 0) {
                diff.at<float>(v, u) = x - y;
                valid.at<std::uint8_t>(v, u) = 255;
            }
        }
}
} // namespace

QColor DepthPanel::overlayColor(Overlay overlay)
{
    switch (overlay) {
    case LooseOverlay: return QColor(255, 150, 30, 170);
    case TightOverlay: return QColor(60, 230, 60, 170);
    case ChangedOverlay: return QColor(255, 40, 255, 150);
    }
    return {};
}

DepthPanel::DepthPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* barWidget = new QWidget(this);
    auto* bar = new FlowLayout(barWidget); // wraps on a narrow screen
    mapCombo_ = new QComboBox(this);
    mapCombo_->addItems(depthColorMapNames());
    mapCombo_->setToolTip(tr("Colour map of the depth images"));
    rightCombo_ = new QComboBox(this);
    rightCombo_->addItem(tr("Ground truth"));
    rightCombo_->addItem(tr("Difference GT \u2212 raw"));
    rightCombo_->addItem(tr("Corrected (model)"));
    rightCombo_->addItem(tr("Corrected \u2212 raw"));
    rightCombo_->addItem(tr("Corrected \u2212 GT"));
    rightCombo_->addItem(tr("Multipath estimate"));
    rightCombo_->setToolTip(tr("What the second view shows"));
    sideBySideBox_ = new QCheckBox(tr("Side by side"), this);
    sideBySideBox_->setChecked(true);
    sideBySideBox_->setToolTip(tr("Off: one view, T toggles raw and ground truth"));
    thirdBox_ = new QCheckBox(tr("+ Corrected"), this);
    thirdBox_->setToolTip(tr("A third view with the model's corrected depth: raw | second view | corrected (J)"));
    bar->addWidget(new QLabel(tr("2D"), this));
    bar->addWidget(mapCombo_);
    bar->addWidget(rightCombo_);
    bar->addWidget(sideBySideBox_);
    bar->addWidget(thirdBox_);
    const QString names[3] = {tr("Loose"), tr("Tight"), tr("Changed")};
    const QString tips[3] = {tr("Loose inliers of stage 1 (1)"), tr("Tight inliers of stage 2 (2)"),
                             tr("Pixels the ground truth changed (3)")};
    for (int i = 0; i < 3; ++i) {
        overlayBoxes_[i] = new QCheckBox(names[i], this);
        overlayBoxes_[i]->setToolTip(tips[i]);
        const QColor c = overlayColor(Overlay(i));
        overlayBoxes_[i]->setStyleSheet(QStringLiteral("QCheckBox { color: rgb(%1,%2,%3); }")
                                            .arg(c.red()).arg(c.green()).arg(c.blue()));
        bar->addWidget(overlayBoxes_[i]);
        connect(overlayBoxes_[i], &QCheckBox::toggled, this,
                [this, i](bool on) { setOverlayVisible(Overlay(i), on); });
    }
    layout->addWidget(barWidget);

    auto* views = new QSplitter(Qt::Horizontal, this);
    views_ = views;
    raw_ = new DepthView(views);
    rightView_ = new DepthView(views);
    third_ = new DepthView(views);
    raw_->setTitle(tr("Raw"));
    rightView_->setTitle(tr("Ground truth"));
    views->addWidget(raw_);
    views->addWidget(rightView_);
    views->addWidget(third_);
    views->setChildrenCollapsible(false);
    layout->addWidget(views, 1);
    for (DepthView* v : {raw_, rightView_, third_})
        for (int i = 0; i < 3; ++i)
            v->setOverlayVisible(i, false);

    connect(mapCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { setColorMap(ColorMap(i)); });
    connect(rightCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { setRight(Right(i)); });
    connect(sideBySideBox_, &QCheckBox::toggled, this, &DepthPanel::setSideBySide);
    connect(thirdBox_, &QCheckBox::toggled, this, &DepthPanel::setThirdVisible);
    // Linked zoom and pan.
    for (DepthView* a : {raw_, rightView_, third_})
        for (DepthView* b : {raw_, rightView_, third_})
            if (a != b)
                connect(a, &DepthView::viewChanged, b, &DepthView::setView);
    for (DepthView* v : {raw_, rightView_, third_}) {
        connect(v, &DepthView::hovered, this,
                [this, v](int u, int vv, float d) { Q_EMIT hovered(u, vv, d, v->kind() == DepthView::Kind::Signed); });
        connect(v, &DepthView::hoverLeft, this, &DepthPanel::hoverLeft);
        connect(v, &DepthView::pixelClicked, this, &DepthPanel::pixelClicked);
    }
    updateVisibility();
}

void DepthPanel::setRaw(const cv::Mat& depthMm)
{
    const bool newShape = depthMm.size() != rawDepth_.size();
    rawDepth_ = depthMm;
    if (newShape)
        updateOrientation();
    raw_->setDepth(depthMm, DepthRange{}); // its own range (compare mode fixed it)
    rawRange_ = raw_->range();
    corrected_ = cv::Mat();
    compared_ = cv::Mat();
    clearResult();
}

void DepthPanel::setCorrected(const cv::Mat& correctedMm)
{
    corrected_ = correctedMm;
    showRight();
}

void DepthPanel::clearCorrected()
{
    corrected_ = cv::Mat();
    showRight();
}

void DepthPanel::setCompared(const cv::Mat& correctedMm)
{
    compared_ = correctedMm;
    showRight();
}

void DepthPanel::clearCompared()
{
    compared_ = cv::Mat();
    showRight();
}

void DepthPanel::setCompareMode(bool on, const QString& nameA, const QString& nameB)
{
    nameA_ = nameA;
    nameB_ = nameB;
    if (on == compare_) {
        showRight();
        return;
    }
    compare_ = on;
    rightCombo_->setEnabled(!on);
    thirdBox_->setEnabled(!on);
    for (QCheckBox* b : overlayBoxes_)
        b->setEnabled(!on);
    for (int i = 0; i < 3; ++i) { // the inlier overlays are of the raw depth's ground truth
        raw_->setOverlayVisible(i, !on && overlayBoxes_[i]->isChecked());
        rightView_->setOverlayVisible(i, !on && overlayBoxes_[i]->isChecked());
    }
    if (!on) {
        raw_->setTitle(tr("Raw"));
        if (!rawDepth_.empty())
            raw_->setDepth(rawDepth_, DepthRange{});
        else
            raw_->clear();
        applyOverlays(); // cleared while a view waited for a model
        setSideBySide(sideBySideBeforeCompare_);
    } else {
        sideBySideBeforeCompare_ = sideBySide_;
        setSideBySide(true);
    }
    updateVisibility();
    showRight();
}

float DepthPanel::rawDepthAt(int u, int v) const
{
    if (rawDepth_.empty() || u < 0 || v < 0 || u >= rawDepth_.cols || v >= rawDepth_.rows)
        return 0.f;
    return rawDepth_.at<float>(v, u);
}

void DepthPanel::applyOverlays()
{
    for (DepthView* v : {raw_, rightView_})
        for (int i = 0; i < 3; ++i)
            v->setOverlay(i, overlayMasks_[i], overlayColor(Overlay(i)));
}

void DepthPanel::showCompare()
{
    const QString a = tr("A: %1").arg(nameA_), b = tr("B: %1").arg(nameB_);
    raw_->setTitle(corrected_.empty() ? tr("%1 (running...)").arg(a) : a);
    rightView_->setTitle(compared_.empty() ? tr("%1 (running...)").arg(b) : b);
    third_->setTitle(tr("A \u2212 B"));
    if (corrected_.empty())
        raw_->clear();
    else
        raw_->setDepth(corrected_, rawRange_);
    if (compared_.empty())
        rightView_->clear();
    else
        rightView_->setDepth(compared_, rawRange_);
    if (corrected_.empty() || compared_.empty() || corrected_.size() != compared_.size()) {
        third_->clear();
        return;
    }
    cv::Mat diff, valid;
    signedDifference(corrected_, compared_, diff, valid);
    third_->setSigned(diff, 0, valid);
}

void DepthPanel::setResult(const tofmpi::GroundTruthResult& r)
{
    r.depth.convertTo(gtDepth_, CV_32FC1);
    correction_ = r.correctionMm;
    valid_ = r.changed;
    mpiBias_ = r.mpiBiasMm;
    if (!mpiBias_.empty())
        cv::compare(mpiBias_, 0, mpiValid_, cv::CMP_NE);
    hasResult_ = true;
    overlayMasks_[LooseOverlay] = r.looseMask;
    overlayMasks_[TightOverlay] = r.tightMask;
    overlayMasks_[ChangedOverlay] = r.changed;
    applyOverlays();
    showRight();
}

void DepthPanel::clearResult()
{
    hasResult_ = false;
    gtDepth_ = cv::Mat();
    correction_ = cv::Mat();
    valid_ = cv::Mat();
    mpiBias_ = cv::Mat();
    mpiValid_ = cv::Mat();
    for (cv::Mat& m : overlayMasks_)
        m = cv::Mat();
    applyOverlays();
    showRight();
}

void DepthPanel::clear()
{
    raw_->clear();
    rawDepth_ = cv::Mat();
    corrected_ = cv::Mat();
    compared_ = cv::Mat();
    clearResult();
}


void DepthPanel::showThird()
{
    if (corrected_.empty()) {
        third_->clear();
        third_->setTitle(tr("Corrected: no model result (Model > Load model)"));
        return;
    }
    third_->setTitle(tr("Corrected (model)"));
    third_->setDepth(corrected_, rawRange_);
    if (raw_->zoom() > 1.0)
        third_->setView(raw_->zoom(), raw_->viewCenter());
}

void DepthPanel::setThirdVisible(bool on)
{
    if (thirdBox_->isChecked() != on)
        thirdBox_->setChecked(on); // comes back here through toggled()
    else
        updateVisibility();
}

bool DepthPanel::thirdVisible() const { return thirdBox_->isChecked(); }

void DepthPanel::showRight()
{
    if (compare_) {
        showCompare();
        return;
    }
    showThird();
    const bool needsGt = right_ == Right::GroundTruth || right_ == Right::Difference ||
                         right_ == Right::CorrectedMinusGt || right_ == Right::MpiBias;
    const bool needsModel = right_ == Right::Corrected || right_ == Right::CorrectedMinusRaw || right_ == Right::CorrectedMinusGt;
    static const char* const titles[] = {QT_TR_NOOP("Ground truth"), QT_TR_NOOP("Difference GT \u2212 raw (changed pixels)"),
                                         QT_TR_NOOP("Corrected (model)"), QT_TR_NOOP("Corrected \u2212 raw"),
                                         QT_TR_NOOP("Corrected \u2212 GT"),
                                         QT_TR_NOOP("Multipath estimate (physical mode, mm)")};
    const QString title = tr(titles[int(right_)]);
    if ((needsGt && !hasResult_) || (needsModel && corrected_.empty())) {
        rightView_->clear();
        rightView_->setTitle(needsModel && corrected_.empty() ? tr("%1: no model result (Model > Load model)").arg(title)
                                                              : title);
        return;
    }
    if (right_ == Right::MpiBias && mpiBias_.empty()) {
        rightView_->clear();
        rightView_->setTitle(tr("%1: the physical mode estimates it (Parameters: Mode)").arg(title));
        return;
    }
    rightView_->setTitle(title);
    cv::Mat diff, valid;
    switch (right_) {
    case Right::GroundTruth: rightView_->setDepth(gtDepth_, rawRange_); break; // the raw view's colours
    case Right::Difference: rightView_->setSigned(correction_, 0, valid_); break;
    case Right::Corrected: rightView_->setDepth(corrected_, rawRange_); break;
    case Right::CorrectedMinusRaw:
        signedDifference(corrected_, rawDepth_, diff, valid);
        rightView_->setSigned(diff, 0, valid);
        break;
    case Right::CorrectedMinusGt:
        signedDifference(corrected_, gtDepth_, diff, valid);
        rightView_->setSigned(diff, 0, valid);
        break;
    case Right::MpiBias: rightView_->setSigned(mpiBias_, 0, mpiValid_); break;
    }
    if (raw_->zoom() > 1.0)
        rightView_->setView(raw_->zoom(), raw_->viewCenter());
}

void DepthPanel::setRight(Right right)
{
    right_ = right;
    if (rightCombo_->currentIndex() != int(right))
        rightCombo_->setCurrentIndex(int(right));
    showRight();
}

void DepthPanel::setSideBySide(bool on)
{
    sideBySide_ = on;
    if (sideBySideBox_->isChecked() != on)
        sideBySideBox_->setChecked(on);
    updateVisibility();
}

void DepthPanel::setShowingRight(bool right)
{
    showingRight_ = right;
    if (sideBySide_)
        setSideBySide(false);
    updateVisibility();
}

void DepthPanel::updateVisibility()
{
    raw_->setVisible(sideBySide_ || !showingRight_);
    rightView_->setVisible(sideBySide_ || showingRight_);
    third_->setVisible(sideBySide_ && (thirdBox_->isChecked() || compare_));
    updateOrientation();
}

void DepthPanel::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    QTimer::singleShot(0, this, [this] { updateOrientation(); }); // once the views have their new size
}

Qt::Orientation DepthPanel::viewsOrientation() const { return views_->orientation(); }

DepthPanel::Arrangement DepthPanel::bestArrangement(QSizeF area, QSize image, int views)
{
    constexpr double kChrome = 36; // the colour bar and its labels under each image
    if (image.isEmpty() || views < 1)
        return {};
    const double w = area.width(), h = area.height(), iw = image.width(), ih = image.height();
    const double side = std::min(w / views / iw, (h - kChrome) / ih);
    const double stacked = std::min(w / iw, (h / views - kChrome) / ih);
    return stacked > side ? Arrangement{Qt::Vertical, stacked} : Arrangement{Qt::Horizontal, side};
}

QSize DepthPanel::viewsArea() const { return views_->size(); }

int DepthPanel::shownViews() const
{
    return int(!raw_->isHidden()) + int(!rightView_->isHidden()) + int(!third_->isHidden());
}

void DepthPanel::updateOrientation()
{
    const int n = shownViews();
    if (rawDepth_.empty() || n < 2 || views_->width() < 10 || views_->height() < 10)
        return;
    const QSize image(rawDepth_.cols, rawDepth_.rows);
    const Arrangement best = bestArrangement(views_->size(), image, n);
    const Qt::Orientation now = views_->orientation();
    // A margin against flipping back and forth at the boundary.
    if (best.orientation != now) {
        const double nowScale = now == Qt::Vertical
                                    ? std::min(double(views_->width()) / image.width(),
                                               (views_->height() / double(n) - 36) / image.height())
                                    : std::min(double(views_->width()) / n / image.width(),
                                               (views_->height() - 36.0) / image.height());
        if (best.scale > nowScale * 1.04) {
            views_->setOrientation(best.orientation);
            views_->setSizes(QList<int>(3, 1000)); // equal shares
        }
    }
}

double DepthPanel::imageFill() const
{
    double fill = 0;
    bool any = false;
    for (const DepthView* v : {raw_, rightView_, third_}) {
        if (v->isHidden() || v->depth().empty() || v->width() <= 0 || v->height() <= 0)
            continue;
        const QRect r = v->imageRect();
        const double f = double(r.width()) * r.height() / (double(v->width()) * v->height());
        fill = any ? std::min(fill, f) : f;
        any = true;
    }
    return fill;
}

void DepthPanel::setOverlayVisible(Overlay overlay, bool visible)
{
    if (overlayBoxes_[overlay]->isChecked() != visible)
        overlayBoxes_[overlay]->setChecked(visible); // re-enters through toggled
    raw_->setOverlayVisible(overlay, visible && !compare_);
    rightView_->setOverlayVisible(overlay, visible && !compare_);
}

bool DepthPanel::overlayVisible(Overlay overlay) const { return overlayBoxes_[overlay]->isChecked(); }

void DepthPanel::setColorMap(ColorMap map)
{
    if (mapCombo_->currentIndex() != int(map))
        mapCombo_->setCurrentIndex(int(map));
    if (raw_->colorMap() == map)
        return;
    raw_->setColorMap(map);
    rightView_->setColorMap(map);
    third_->setColorMap(map);
    showRight();
    Q_EMIT colorMapChanged(map);
}

ColorMap DepthPanel::colorMap() const { return raw_->colorMap(); }

void DepthPanel::setMarker(const QPoint& pixel)
{
    raw_->setMarker(pixel);
    rightView_->setMarker(pixel);
    third_->setMarker(pixel);
}

// ------------------------------------------------------------------------------------------

CloudPanel::CloudPanel(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto* barWidget = new QWidget(this);
    auto* bar = new FlowLayout(barWidget); // wraps on a narrow screen
    showCombo_ = new QComboBox(this);
    showCombo_->addItem(tr("Raw cloud"));
    showCombo_->addItem(tr("Ground-truth cloud"));
    showCombo_->addItem(tr("Both: GT floor over raw"));
    showCombo_->setToolTip(tr("Which cloud the 3D view shows (G cycles)"));
    colorCombo_ = new QComboBox(this);
    colorCombo_->addItem(tr("Colour by depth"));
    colorCombo_->addItem(tr("Colour by inlier class"));
    colorCombo_->addItem(tr("Colour by multipath estimate"));
    colorCombo_->addItem(tr("Colour by correction (GT \u2212 raw)"));
    colorCombo_->setToolTip(tr("Inlier classes: green tight, cyan rectified floor, orange loose only. Correction: blue where the ground truth is nearer than the raw depth, red where farther"));
    planesBox_ = new QCheckBox(tr("Planes"), this);
    planesBox_->setChecked(true);
    planesBox_->setToolTip(tr("The loose (orange) and tight (green) planes as patches"));
    auto* reset = new QToolButton(this);
    reset->setText(tr("Reset view"));
    reset->setToolTip(tr("Look from the sensor again (Ctrl+R)"));
    bar->addWidget(new QLabel(tr("3D"), this));
    bar->addWidget(showCombo_);
    bar->addWidget(colorCombo_);
    bar->addWidget(planesBox_);
    besideBox_ = new QCheckBox(tr("Corrected beside"), this);
    besideBox_->setToolTip(tr("The correction model's cloud in a second view with the same camera (B)"));
    bar->addWidget(reset);
    bar->addWidget(besideBox_);
    layout->addWidget(barWidget);
    auto* views = new QSplitter(Qt::Horizontal, this);
    view_ = new CloudView(views);
    // The views beside it, each under a caption (a label cannot lie over the GL window).
    auto boxed = [&](QWidget*& box, QLabel*& caption, const QString& text) {
        box = new QWidget(views);
        auto* v = new QVBoxLayout(box);
        v->setContentsMargins(0, 0, 0, 0);
        v->setSpacing(0);
        caption = new QLabel(text, box);
        caption->setContentsMargins(6, 1, 6, 1);
        v->addWidget(caption);
        auto* view = new CloudView(box);
        view->shareCameraOf(view_);
        view->setAxesVisible(false);
        v->addWidget(view, 1);
        box->hide();
        return view;
    };
    corrected_ = boxed(correctedBox_, correctedCaption_, tr("Corrected (model)"));
    compared_ = boxed(comparedBox_, comparedCaption_, tr("Model B"));
    views->addWidget(view_);
    views->addWidget(correctedBox_);
    views->addWidget(comparedBox_);
    layout->addWidget(views, 1);
    // Linked cameras: a render of one view that moved the shared camera renders the others.
    for (CloudView* v : {view_, corrected_, compared_})
        connect(v, &CloudView::rendered, this, [this, v] { followCamera(v); });
    connect(besideBox_, &QCheckBox::toggled, this, &CloudPanel::setCorrectedBeside);

    connect(showCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { view_->setShowMode(CloudView::Show(i)); });
    connect(colorCombo_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this](int i) { view_->setColorBy(CloudView::ColorBy(i)); });
    connect(planesBox_, &QCheckBox::toggled, view_, &CloudView::setPlanesVisible);
    connect(reset, &QToolButton::clicked, view_, &CloudView::resetCamera);
}

void CloudPanel::cycleShow() { showCombo_->setCurrentIndex((showCombo_->currentIndex() + 1) % 3); }

void CloudPanel::followCamera(CloudView* from)
{
    const auto pose = from->cameraPose();
    if (pose == lastPose_)
        return;
    lastPose_ = pose;
    for (CloudView* to : {view_, corrected_, compared_})
        if (to != from && to->isVisible())
            to->update();
}

void CloudPanel::setCorrectedCloud(const tofmpi::PointCloud& cloud, tofmpi::DepthKind colourBy,
                                   const DepthRange& range)
{
    corrected_->setCloud(cloud, colourBy, range);
}

void CloudPanel::clearCorrected() { corrected_->clear(); }

void CloudPanel::setComparedCloud(const tofmpi::PointCloud& cloud, tofmpi::DepthKind colourBy, const DepthRange& range)
{
    compared_->setCloud(cloud, colourBy, range);
}

void CloudPanel::clearCompared() { compared_->clear(); }

void CloudPanel::setCompareVisible(bool on)
{
    if (on == !comparedBox_->isHidden())
        return;
    if (on) {
        besideBeforeCompare_ = correctedBeside();
        setCorrectedBeside(true);
    } else {
        setCaptions({}, {});
        setCorrectedBeside(besideBeforeCompare_);
    }
    comparedBox_->setVisible(on);
}

void CloudPanel::setCorrectedBeside(bool on)
{
    if (besideBox_->isChecked() != on)
        besideBox_->setChecked(on); // comes back here through toggled()
    else
        correctedBox_->setVisible(on);
}

bool CloudPanel::correctedBeside() const { return !correctedBox_->isHidden(); }

void CloudPanel::setCaptions(const QString& corrected, const QString& compared)
{
    correctedCaption_->setText(corrected.isEmpty() ? tr("Corrected (model)") : corrected);
    comparedCaption_->setText(compared.isEmpty() ? tr("Model B") : compared);
}

QString CloudPanel::correctedCaption() const { return correctedCaption_->text(); }
QString CloudPanel::comparedCaption() const { return comparedCaption_->text(); }

} // namespace tofmpi::gui
