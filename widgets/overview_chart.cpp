#include "overview_chart.h"

#include "frame_browser.h"

#include "review/model_scan.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineSeries>
#include <QMouseEvent>
#include <QRubberBand>
#include <QScatterSeries>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tofmpi::gui {

namespace {
constexpr int kColumnOf[OverviewChart::QuantityCount] = {
    FrameTableModel::RmsRaw, FrameTableModel::RmsGt,  FrameTableModel::Inliers,
    FrameTableModel::Fill,   FrameTableModel::Normals, FrameTableModel::Pitch,
    FrameTableModel::Roll,   FrameTableModel::Mpi,     FrameTableModel::Warnings,
    FrameTableModel::Model};
constexpr tofmpi::FrameStatus kStatuses[4] = {tofmpi::FrameStatus::Pending, tofmpi::FrameStatus::Accepted,
                                              tofmpi::FrameStatus::Rejected, tofmpi::FrameStatus::Flagged};
} // namespace

OverviewChart::OverviewChart(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setSpacing(2);
    auto* top = new QHBoxLayout;
    quantity_ = new QComboBox(this);
    const QString names[QuantityCount] = {tr("Floor RMS raw (mm)"), tr("Floor RMS ground truth (mm)"),
                                          tr("Tight inliers (%)"),  tr("Fill rate (%)"),
                                          tr("Loose vs tight normal (\u00b0)"), tr("Floor axis pitch (\u00b0)"),
                                          tr("Floor axis roll (\u00b0)"), tr("Multipath estimate (mm)"),
                                          tr("Warnings"), tr("Model error on the floor (mm)")};
    for (const QString& n : names)
        quantity_->addItem(n);
    quantity_->setToolTip(tr("The quality drawn over the frame index; click a point to go to its frame, "
                             "drag along the frames to list a range in the frame table"));
    rangeLabel_ = new QLabel(this);
    clearRange_ = new QToolButton(this);
    clearRange_->setText(tr("All frames"));
    clearRange_->setToolTip(tr("List every frame again"));
    clearRange_->hide();
    top->addWidget(quantity_);
    top->addWidget(rangeLabel_, 1);
    top->addWidget(clearRange_);
    layout->addLayout(top);

    chart_ = new QChart;
    chart_->legend()->setVisible(false); // the statuses' colours are the frame table's
    chart_->setMargins(QMargins(2, 2, 2, 2));
    chart_->setBackgroundRoundness(0);
    axisX_ = new QValueAxis(chart_);
    axisY_ = new QValueAxis(chart_);
    axisX_->setLabelFormat(QStringLiteral("%d"));
    axisY_->setLabelFormat(QStringLiteral("%.3g"));
    axisY_->setTickCount(3);
    chart_->addAxis(axisX_, Qt::AlignBottom);
    chart_->addAxis(axisY_, Qt::AlignLeft);
    for (int i = 0; i < 4; ++i) {
        series_[i] = new QScatterSeries(chart_);
        series_[i]->setName(statusDisplayName(kStatuses[i]));
        series_[i]->setColor(statusColor(kStatuses[i]));
        series_[i]->setBorderColor(statusColor(kStatuses[i]));
        series_[i]->setMarkerSize(6);
        series_[i]->setUseOpenGL(false);
        chart_->addSeries(series_[i]);
        series_[i]->attachAxis(axisX_);
        series_[i]->attachAxis(axisY_);
    }
    marker_ = new QLineSeries(chart_);
    marker_->setName(tr("shown"));
    marker_->setColor(QColor(30, 110, 220));
    chart_->addSeries(marker_);
    marker_->attachAxis(axisX_);
    marker_->attachAxis(axisY_);
    view_ = new QChartView(chart_, this);
    view_->setRenderHint(QPainter::Antialiasing, false);
    view_->setMinimumHeight(90);
    view_->viewport()->installEventFilter(this);
    band_ = new QRubberBand(QRubberBand::Rectangle, view_->viewport());
    layout->addWidget(view_, 1);

    connect(quantity_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { refresh(); });
    connect(clearRange_, &QToolButton::clicked, this, &OverviewChart::clearRange);
}

void OverviewChart::setProject(const tofmpi::ReviewProject* project)
{
    project_ = project;
    range_ = {-1, -1};
    rangeLabel_->clear();
    clearRange_->hide();
    refresh();
}

void OverviewChart::setModelKey(const std::string& key)
{
    modelKey_ = key;
    refresh();
}

void OverviewChart::setQuantity(Quantity q) { quantity_->setCurrentIndex(int(q)); }

OverviewChart::Quantity OverviewChart::quantity() const { return Quantity(std::max(0, quantity_->currentIndex())); }

std::array<int, 4> OverviewChart::pointCounts() const
{
    std::array<int, 4> n{};
    for (int i = 0; i < 4; ++i)
        n[std::size_t(i)] = int(series_[i]->count());
    return n;
}

void OverviewChart::refresh()
{
    QList<QPointF> points[4];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const int frames = project_ ? project_->frameCount() : 0;
    if (project_) {
        const int column = kColumnOf[quantity()];
        for (const tofmpi::FrameReview& f : project_->frames()) {
            const tofmpi::ModelError* e =
                column == FrameTableModel::Model ? tofmpi::currentModelError(*project_, f.index, modelKey_) : nullptr;
            const double v = column != FrameTableModel::Model ? FrameTableModel::qualityValue(f.summary, column)
                             : e && e->valid                  ? e->floorRmsMm
                                                              : std::numeric_limits<double>::quiet_NaN();
            if (!std::isfinite(v))
                continue;
            points[int(f.status)].append(QPointF(f.index, v));
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    }
    for (int i = 0; i < 4; ++i)
        series_[std::size_t(i)]->replace(points[int(kStatuses[i])]);
    if (!std::isfinite(lo))
        lo = 0, hi = 1;
    const double pad = std::max(1e-3, 0.06 * (hi - lo));
    yMin_ = lo - pad, yMax_ = hi + pad;
    axisX_->setRange(-0.5, std::max(1, frames) - 0.5);
    // Ticks on whole frames: 1, 2 or 5 times a power of ten, about eight of them.
    const double raw = std::max(1.0, frames / 8.0), power = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / power < 2 ? power : raw / power < 5 ? 2 * power : 5 * power;
    axisX_->setTickType(QValueAxis::TicksDynamic);
    axisX_->setTickAnchor(0.0);
    axisX_->setTickInterval(std::max(1.0, std::round(step)));
    axisY_->setRange(yMin_, yMax_);
    updateMarker();
}

void OverviewChart::setCurrentFrame(int frame)
{
    current_ = frame;
    updateMarker();
}

void OverviewChart::updateMarker()
{
    if (current_ < 0 || !project_)
        marker_->clear();
    else
        marker_->replace({QPointF(current_, yMin_), QPointF(current_, yMax_)});
}

int OverviewChart::frameAt(const QPoint& pos) const
{
    if (!project_ || project_->frameCount() == 0 || !chart_->plotArea().contains(view_->mapToScene(pos)))
        return -1;
    const QPointF value = chart_->mapToValue(view_->mapToScene(pos), series_[0]);
    return std::clamp(int(std::lround(value.x())), 0, project_->frameCount() - 1);
}

QPoint OverviewChart::positionOf(int frame) const
{
    const QPointF scene = chart_->mapToPosition(QPointF(frame, yMin_ + 0.1 * (yMax_ - yMin_)), series_[0]);
    return view_->mapFromScene(scene);
}

void OverviewChart::clearRange()
{
    range_ = {-1, -1};
    rangeLabel_->clear();
    clearRange_->hide();
    Q_EMIT rangeSelected(-1, -1);
}

bool OverviewChart::eventFilter(QObject* watched, QEvent* event)
{
    if (watched != view_->viewport())
        return QWidget::eventFilter(watched, event);
    auto* mouse = dynamic_cast<QMouseEvent*>(event);
    if (!mouse || mouse->button() == Qt::RightButton)
        return false;
    const QPoint pos = mouse->position().toPoint();
    if (event->type() == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton) {
        pressed_ = true;
        pressAt_ = pos;
        band_->setGeometry(QRect(pos, QSize()));
        band_->show();
        return true;
    }
    if (event->type() == QEvent::MouseMove && pressed_) {
        const QRect plot = view_->mapFromScene(chart_->plotArea()).boundingRect();
        band_->setGeometry(QRect(QPoint(std::min(pressAt_.x(), pos.x()), plot.top()),
                                 QPoint(std::max(pressAt_.x(), pos.x()), plot.bottom())));
        return true;
    }
    if (event->type() == QEvent::MouseButtonRelease && pressed_) {
        pressed_ = false;
        band_->hide();
        if (std::abs(pos.x() - pressAt_.x()) < 5) { // a click
            const int frame = frameAt(pos);
            if (frame >= 0)
                Q_EMIT frameActivated(frame);
            return true;
        }
        // Both ends clamped into the plot (a drag may start on the axis labels or leave the plot).
        const QRect plot = view_->mapFromScene(chart_->plotArea()).boundingRect();
        auto inPlot = [&](int x) { return QPoint(std::clamp(x, plot.left() + 1, plot.right() - 1), plot.center().y()); };
        const int a = frameAt(inPlot(std::min(pressAt_.x(), pos.x())));
        const int b = frameAt(inPlot(std::max(pressAt_.x(), pos.x())));
        if (a < 0 || b < 0)
            return true;
        range_ = {a, b};
        rangeLabel_->setText(tr("frames %1\u2013%2 listed").arg(a).arg(b));
        clearRange_->show();
        Q_EMIT rangeSelected(a, b);
        return true;
    }
    return false;
}

} // namespace tofmpi::gui
