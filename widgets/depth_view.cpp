#include "depth_view.h"

#include <QLinearGradient>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>

#include <algorithm>
#include <array>
#include <cmath>

namespace tofmpi::gui {

namespace {
constexpr int kBarHeight = 14;   // colour bar
constexpr int kStripHeight = 40; // bar + labels below the image
constexpr int kMargin = 6;
const QColor kBackground(28, 28, 30);
} // namespace

QRgb turboColor(float t)
{
    // Published polynomial approximation of Turbo (coefficients of 1, t, ..., t^5).
    static constexpr double r[6] = {0.13572138, 4.61539260, -42.66032258, 132.13108234,
                                    -152.94239396, 59.28637943};
    static constexpr double g[6] = {0.09140261, 2.19418839, 4.84296658, -14.18503333,
                                    4.27729857, 2.82956604};
    static constexpr double b[6] = {0.10667330, 12.64194608, -60.58204836, 110.36276771,
                                    -89.90310912, 27.34824973};
    const double x = std::isfinite(t) ? std::clamp(double(t), 0.0, 1.0) : 0.0;
    auto poly = [x](const double* c) {
        const double v = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
        return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
    };
    return qRgb(poly(r), poly(g), poly(b));
}

const QRgb* turboTable()
{
    static const std::array<QRgb, 256> table = [] {
        std::array<QRgb, 256> t{};
        for (int i = 0; i < 256; ++i)
            t[std::size_t(i)] = turboColor(float(i) / 255.f);
        return t;
    }();
    return table.data();
}

QRgb depthColor(float depthMm, const DepthRange& range)
{
    if (!(depthMm > 0) || !std::isfinite(depthMm) || !range.valid())
        return invalidDepthColor();
    const float t = (depthMm - range.minMm) / (range.maxMm - range.minMm);
    const int i = std::clamp(int(t * 255.f + 0.5f), 0, 255);
    return turboTable()[i];
}

DepthRange robustRange(std::vector<float>& values, double lowPercent, double highPercent)
{
    if (values.empty())
        return {};
    const auto n = values.size();
    auto at = [&](double percent) {
        const auto k = std::min(n - 1, std::size_t(std::clamp(percent, 0.0, 100.0) / 100.0 *
                                                    double(n - 1) + 0.5));
        std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(k), values.end());
        return values[k];
    };
    DepthRange range{at(lowPercent), at(highPercent)};
    if (!range.valid()) {
        const float v = range.minMm;
        range = {std::max(0.f, v - 1.f), v + 1.f};
    }
    return range;
}

DepthRange robustDepthRange(const cv::Mat& depthMm, double lowPercent, double highPercent)
{
    if (depthMm.empty() || depthMm.type() != CV_32FC1)
        return {};
    // A regular subsample of at most ~120k pixels is plenty for two percentiles.
    const std::size_t total = depthMm.total();
    const int step = int(std::max<std::size_t>(1, total / 120000));
    std::vector<float> values;
    values.reserve(total / std::size_t(step) + 1);
    for (int v = 0; v < depthMm.rows; ++v) {
        const float* row = depthMm.ptr<float>(v);
        for (int u = (v * 7) % step; u < depthMm.cols; u += step)
            if (row[u] > 0 && std::isfinite(row[u]))
                values.push_back(row[u]);
    }
    return robustRange(values, lowPercent, highPercent);
}

QImage colorizeDepth(const cv::Mat& depthMm, const DepthRange& range)
{
    if (depthMm.empty() || depthMm.type() != CV_32FC1)
        return {};
    QImage image(depthMm.cols, depthMm.rows, QImage::Format_RGB32);
    const QRgb* table = turboTable();
    const QRgb invalid = invalidDepthColor();
    const float lo = range.minMm;
    const float scale = range.valid() ? 255.f / (range.maxMm - range.minMm) : 0.f;
    for (int v = 0; v < depthMm.rows; ++v) {
        const float* src = depthMm.ptr<float>(v);
        auto* dst = reinterpret_cast<QRgb*>(image.scanLine(v));
        for (int u = 0; u < depthMm.cols; ++u) {
            const float d = src[u];
            if (!(d > 0) || !std::isfinite(d) || scale == 0.f) {
                dst[u] = invalid;
                continue;
            }
            const int i = int((d - lo) * scale + 0.5f);
            dst[u] = table[std::clamp(i, 0, 255)];
        }
    }
    return image;
}

// ------------------------------------------------------------------------------------------

DepthView::DepthView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void DepthView::setDepth(const cv::Mat& depthMm)
{
    if (depthMm.empty()) {
        clear();
        return;
    }
    if (depthMm.type() == CV_32FC1)
        depth_ = depthMm;
    else
        depthMm.convertTo(depth_, CV_32FC1);
    range_ = fixedRange_.valid() ? fixedRange_ : robustDepthRange(depth_);
    image_ = colorizeDepth(depth_, range_);
    if (hoverPos_.x() >= 0)
        updateHover(hoverPos_);
    update();
}

void DepthView::clear()
{
    depth_ = cv::Mat();
    image_ = QImage();
    range_ = {};
    hoverPixel_ = {-1, -1};
    hoverText_.clear();
    update();
}

void DepthView::setFixedRange(const DepthRange& range)
{
    fixedRange_ = range;
    if (!depth_.empty())
        setDepth(depth_);
}

QRect DepthView::imageRect() const
{
    if (image_.isNull())
        return {};
    const QRect area(kMargin, kMargin, width() - 2 * kMargin,
                     height() - 2 * kMargin - kStripHeight);
    if (area.width() <= 0 || area.height() <= 0)
        return {};
    QSize size = image_.size();
    size.scale(area.size(), Qt::KeepAspectRatio);
    return QRect(area.x() + (area.width() - size.width()) / 2,
                 area.y() + (area.height() - size.height()) / 2, size.width(), size.height());
}

QRect DepthView::barRect() const
{
    const QRect img = imageRect();
    const int left = img.isEmpty() ? kMargin : img.left();
    const int w = img.isEmpty() ? width() - 2 * kMargin : img.width();
    const int top = height() - kMargin - kStripHeight + 6;
    return QRect(left, top, std::max(1, w), kBarHeight);
}

QPoint DepthView::pixelAt(const QPointF& pos) const
{
    const QRect r = imageRect();
    if (r.isEmpty())
        return {-1, -1};
    const double fx = (pos.x() - r.x()) / r.width();
    const double fy = (pos.y() - r.y()) / r.height();
    if (fx < 0 || fy < 0 || fx >= 1 || fy >= 1)
        return {-1, -1};
    return QPoint(std::min(image_.width() - 1, int(fx * image_.width())),
                  std::min(image_.height() - 1, int(fy * image_.height())));
}

float DepthView::depthAt(int u, int v) const
{
    if (depth_.empty() || u < 0 || v < 0 || u >= depth_.cols || v >= depth_.rows)
        return 0.f;
    const float d = depth_.at<float>(v, u);
    return (d > 0 && std::isfinite(d)) ? d : 0.f;
}

QString DepthView::formatValue(int u, int v, float depthMm)
{
    if (depthMm > 0)
        return QStringLiteral("%1, %2: %3 mm").arg(u).arg(v).arg(double(depthMm), 0, 'f', 0);
    return QStringLiteral("%1, %2: no depth").arg(u).arg(v);
}

void DepthView::updateHover(const QPointF& pos)
{
    hoverPos_ = pos;
    const QPoint p = pixelAt(pos);
    if (p.x() < 0) {
        const bool was = hoverPixel_.x() >= 0;
        hoverPixel_ = {-1, -1};
        hoverText_.clear();
        if (was) {
            update();
            Q_EMIT hoverLeft();
        }
        return;
    }
    hoverPixel_ = p;
    const float d = depthAt(p.x(), p.y());
    hoverText_ = formatValue(p.x(), p.y(), d);
    update(barRect().adjusted(-kMargin, -4, kMargin, kStripHeight));
    Q_EMIT hovered(p.x(), p.y(), d);
}

void DepthView::mouseMoveEvent(QMouseEvent* event)
{
    updateHover(event->position());
    QWidget::mouseMoveEvent(event);
}

void DepthView::leaveEvent(QEvent* event)
{
    hoverPos_ = {-1, -1};
    updateHover(hoverPos_);
    QWidget::leaveEvent(event);
}

void DepthView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), kBackground);
    const QRect img = imageRect();
    if (img.isEmpty()) {
        p.setPen(QColor(160, 160, 160));
        p.drawText(rect(), Qt::AlignCenter, tr("No depth image"));
        return;
    }
    p.setRenderHint(QPainter::SmoothPixmapTransform, false); // crisp pixels when zoomed
    p.drawImage(img, image_);

    // Colour bar with the range.
    const QRect bar = barRect();
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= 16; ++i)
        gradient.setColorAt(i / 16.0, QColor::fromRgb(turboColor(float(i) / 16.f)));
    p.fillRect(bar, gradient);
    p.setPen(QColor(120, 120, 120));
    p.drawRect(bar.adjusted(0, 0, -1, -1));

    p.setPen(QColor(220, 220, 220));
    const QRect labels(bar.left(), bar.bottom() + 2, bar.width(), kStripHeight - kBarHeight - 8);
    if (range_.valid()) {
        p.drawText(labels, Qt::AlignLeft | Qt::AlignTop,
                   QStringLiteral("%1 mm").arg(double(range_.minMm), 0, 'f', 0));
        p.drawText(labels, Qt::AlignRight | Qt::AlignTop,
                   QStringLiteral("%1 mm").arg(double(range_.maxMm), 0, 'f', 0));
    }
    if (!hoverText_.isEmpty()) {
        p.drawText(labels, Qt::AlignHCenter | Qt::AlignTop, hoverText_);
        // Mark the hovered value on the bar.
        const float d = depthAt(hoverPixel_.x(), hoverPixel_.y());
        if (d > 0 && range_.valid()) {
            const double t = std::clamp((d - range_.minMm) / (range_.maxMm - range_.minMm), 0.f, 1.f);
            const int x = bar.left() + int(t * (bar.width() - 1));
            p.setPen(QPen(Qt::white, 2));
            p.drawLine(x, bar.top() - 3, x, bar.bottom() + 1);
        }
    }
}

} // namespace tofmpi::gui
