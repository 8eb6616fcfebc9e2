#include "depth_view.h"

#include <QLinearGradient>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QWheelEvent>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

namespace tofmpi::gui {

namespace {
constexpr int kBarHeight = 14;   // colour bar
constexpr int kStripHeight = 40; // bar + labels below the image
constexpr int kMargin = 6;
constexpr double kMaxZoom = 64.0;
const QColor kBackground(28, 28, 30);

bool validDepth(float d) { return d > 0 && std::isfinite(d); }
} // namespace

QRgb depthColor(float depthMm, const DepthRange& range, ColorMap map)
{
    if (!validDepth(depthMm) || !range.valid())
        return invalidDepthColor();
    const float t = (depthMm - range.minMm) / (range.maxMm - range.minMm);
    return colorTable(map)[std::clamp(int(t * 255.f + 0.5f), 0, 255)];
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
            if (validDepth(row[u]))
                values.push_back(row[u]);
    }
    return robustRange(values, lowPercent, highPercent);
}

QImage colorizeDepth(const cv::Mat& depthMm, const DepthRange& range, ColorMap map)
{
    if (depthMm.empty() || depthMm.type() != CV_32FC1)
        return {};
    QImage image(depthMm.cols, depthMm.rows, QImage::Format_RGB32);
    const QRgb* table = colorTable(map);
    const QRgb invalid = invalidDepthColor();
    const float lo = range.minMm;
    const float scale = range.valid() ? 255.f / (range.maxMm - range.minMm) : 0.f;
    for (int v = 0; v < depthMm.rows; ++v) {
        const float* src = depthMm.ptr<float>(v);
        auto* dst = reinterpret_cast<QRgb*>(image.scanLine(v));
        for (int u = 0; u < depthMm.cols; ++u) {
            const float d = src[u];
            if (!validDepth(d) || scale == 0.f) {
                dst[u] = invalid;
                continue;
            }
            dst[u] = table[std::clamp(int((d - lo) * scale + 0.5f), 0, 255)];
        }
    }
    return image;
}

QImage colorizeSigned(const cv::Mat& values, float limitMm, const cv::Mat& valid)
{
    if (values.empty() || values.type() != CV_32FC1)
        return {};
    QImage image(values.cols, values.rows, QImage::Format_RGB32);
    const QRgb* table = colorTable(ColorMap::Diverging);
    const float scale = limitMm > 0 ? 127.5f / limitMm : 0.f;
    const bool useMask = !valid.empty() && valid.size == values.size && valid.type() == CV_8UC1;
    for (int v = 0; v < values.rows; ++v) {
        const float* src = values.ptr<float>(v);
        const std::uint8_t* ok = useMask ? valid.ptr<std::uint8_t>(v) : nullptr;
        auto* dst = reinterpret_cast<QRgb*>(image.scanLine(v));
        for (int u = 0; u < values.cols; ++u) {
            if ((ok && !ok[u]) || !std::isfinite(src[u])) {
                dst[u] = invalidDepthColor();
                continue;
            }
            dst[u] = table[std::clamp(int(127.5f + src[u] * scale + 0.5f), 0, 255)];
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
    setFocusPolicy(Qt::ClickFocus);
}

void DepthView::setDepth(const cv::Mat& depthMm, const DepthRange& fixedRange)
{
    fixedRange_ = fixedRange;
    setDepth(depthMm);
}

void DepthView::setDepth(const cv::Mat& depthMm)
{
    if (depthMm.empty()) {
        clear();
        return;
    }
    const bool sameSize = !depth_.empty() && depth_.size == depthMm.size;
    if (depthMm.type() == CV_32FC1)
        depth_ = depthMm;
    else
        depthMm.convertTo(depth_, CV_32FC1);
    kind_ = Kind::Depth;
    valid_ = cv::Mat();
    if (!sameSize)
        resetView();
    recolor();
}

void DepthView::setSigned(const cv::Mat& valuesMm, float limitMm, const cv::Mat& valid)
{
    if (valuesMm.empty() || valuesMm.type() != CV_32FC1) {
        clear();
        return;
    }
    const bool sameSize = !depth_.empty() && depth_.size == valuesMm.size;
    depth_ = valuesMm;
    valid_ = valid;
    kind_ = Kind::Signed;
    if (limitMm <= 0) {
        std::vector<float> mags;
        mags.reserve(valuesMm.total() / 4 + 1);
        const bool useMask = !valid.empty() && valid.size == valuesMm.size;
        for (int v = 0; v < valuesMm.rows; v += 2) {
            const float* src = valuesMm.ptr<float>(v);
            for (int u = 0; u < valuesMm.cols; u += 2)
                if ((!useMask || valid.at<std::uint8_t>(v, u)) && src[u] != 0 && std::isfinite(src[u]))
                    mags.push_back(std::abs(src[u]));
        }
        limitMm = 1.f;
        if (!mags.empty()) {
            const auto k = std::size_t(0.99 * double(mags.size() - 1));
            std::nth_element(mags.begin(), mags.begin() + std::ptrdiff_t(k), mags.end());
            limitMm = std::max(1.f, mags[k]);
        }
    }
    signedLimit_ = limitMm;
    if (!sameSize)
        resetView();
    recolor();
}

void DepthView::recolor()
{
    if (depth_.empty())
        return;
    if (kind_ == Kind::Depth) {
        range_ = fixedRange_.valid() ? fixedRange_ : robustDepthRange(depth_);
        image_ = colorizeDepth(depth_, range_, map_);
    } else {
        range_ = {-signedLimit_, signedLimit_};
        image_ = colorizeSigned(depth_, signedLimit_, valid_);
    }
    clampView(); // a view reset before the first image centres on it now
    compose();
    if (hoverPos_.x() >= 0)
        updateHover(hoverPos_);
    update();
}

void DepthView::compose()
{
    composed_ = image_;
    if (composed_.isNull())
        return;
    bool any = false;
    for (const Overlay& o : overlays_)
        any = any || (o.visible && !o.mask.empty() && o.mask.cols == composed_.width() &&
                      o.mask.rows == composed_.height());
    if (!any)
        return;
    // With overlays the image is drawn in dimmed grey so that the tints stand out on any
    // colour map.
    for (int v = 0; v < composed_.height(); ++v) {
        auto* px = reinterpret_cast<QRgb*>(composed_.scanLine(v));
        for (int u = 0; u < composed_.width(); ++u) {
            const int g = 30 + qGray(px[u]) * 3 / 5;
            px[u] = qRgb(g, g, g);
        }
    }
    for (const Overlay& o : overlays_) {
        if (!o.visible || o.mask.empty() || o.mask.cols != composed_.width() ||
            o.mask.rows != composed_.height())
            continue;
        const int a = o.color.alpha();
        const int r = o.color.red() * a, g = o.color.green() * a, b = o.color.blue() * a;
        const int keep = 255 - a;
        for (int v = 0; v < composed_.height(); ++v) {
            const std::uint8_t* m = o.mask.ptr<std::uint8_t>(v);
            auto* px = reinterpret_cast<QRgb*>(composed_.scanLine(v));
            for (int u = 0; u < composed_.width(); ++u) {
                if (!m[u])
                    continue;
                const QRgb c = px[u];
                px[u] = qRgb((qRed(c) * keep + r) / 255, (qGreen(c) * keep + g) / 255,
                             (qBlue(c) * keep + b) / 255);
            }
        }
    }
}

void DepthView::clear()
{
    depth_ = cv::Mat();
    valid_ = cv::Mat();
    image_ = QImage();
    composed_ = QImage();
    range_ = {};
    for (Overlay& o : overlays_)
        o = Overlay{cv::Mat(), o.color, o.visible, 0};
    hoverPixel_ = {-1, -1};
    hoverText_.clear();
    update();
}

void DepthView::setFixedRange(const DepthRange& range)
{
    fixedRange_ = range;
    recolor();
}

void DepthView::setColorMap(ColorMap map)
{
    if (map == map_)
        return;
    map_ = map;
    recolor();
}

void DepthView::setTitle(const QString& title)
{
    title_ = title;
    update();
}

void DepthView::setOverlay(int layer, const cv::Mat& mask, const QColor& color)
{
    if (layer < 0 || layer >= kOverlays)
        return;
    Overlay& o = overlays_[std::size_t(layer)];
    o.mask = mask;
    o.color = color;
    o.pixels = mask.empty() ? 0 : cv::countNonZero(mask);
    compose();
    update();
}

void DepthView::setOverlayVisible(int layer, bool visible)
{
    if (layer < 0 || layer >= kOverlays || overlays_[std::size_t(layer)].visible == visible)
        return;
    overlays_[std::size_t(layer)].visible = visible;
    compose();
    update();
}

bool DepthView::overlayVisible(int layer) const
{
    return layer >= 0 && layer < kOverlays && overlays_[std::size_t(layer)].visible;
}

int DepthView::overlayPixels(int layer) const
{
    return layer >= 0 && layer < kOverlays ? overlays_[std::size_t(layer)].pixels : 0;
}

void DepthView::setMarker(const QPoint& pixel)
{
    if (pixel == marker_)
        return;
    marker_ = pixel;
    update();
}

// ---- geometry ------------------------------------------------------------------------------

QRect DepthView::area() const
{
    return QRect(kMargin, kMargin, width() - 2 * kMargin, height() - 2 * kMargin - kStripHeight);
}

double DepthView::scale() const
{
    const QRect a = area();
    if (image_.isNull() || a.width() <= 0 || a.height() <= 0)
        return 0;
    const double fit = std::min(double(a.width()) / image_.width(), double(a.height()) / image_.height());
    return fit * zoom_;
}

void DepthView::clampView()
{
    if (image_.isNull())
        return;
    zoom_ = std::clamp(zoom_, 1.0, kMaxZoom);
    if (center_.x() < 0)
        center_ = QPointF(image_.width() / 2.0, image_.height() / 2.0);
    center_.setX(std::clamp(center_.x(), 0.0, double(image_.width())));
    center_.setY(std::clamp(center_.y(), 0.0, double(image_.height())));
    if (zoom_ == 1.0)
        center_ = QPointF(image_.width() / 2.0, image_.height() / 2.0);
}

void DepthView::setView(double zoom, const QPointF& center)
{
    zoom_ = zoom;
    center_ = center;
    clampView();
    update();
}

void DepthView::resetView()
{
    zoom_ = 1.0;
    center_ = QPointF(-1, -1);
    clampView();
    update();
}

void DepthView::zoomAt(const QPointF& widgetPos, double factor)
{
    const double s0 = scale();
    if (s0 <= 0)
        return;
    const QPointF c = QRectF(area()).center();
    const QPointF imgPt = center_ + (widgetPos - c) / s0;
    zoom_ = std::clamp(zoom_ * factor, 1.0, kMaxZoom);
    const double s1 = scale();
    center_ = imgPt - (widgetPos - c) / s1; // keep imgPt under the cursor
    clampView();
    update();
    Q_EMIT viewChanged(zoom_, center_);
}

QRect DepthView::imageRect() const
{
    const double s = scale();
    if (s <= 0)
        return {};
    const QPointF c = QRectF(area()).center();
    const QPointF topLeft = c - center_ * s;
    return QRectF(topLeft, QSizeF(image_.width() * s, image_.height() * s)).toAlignedRect();
}

QPoint DepthView::pixelAt(const QPointF& pos) const
{
    const double s = scale();
    if (s <= 0 || !area().contains(pos.toPoint()))
        return {-1, -1};
    const QPointF p = center_ + (pos - QRectF(area()).center()) / s;
    if (p.x() < 0 || p.y() < 0 || p.x() >= image_.width() || p.y() >= image_.height())
        return {-1, -1};
    return QPoint(int(p.x()), int(p.y()));
}

QPointF DepthView::widgetPosOf(const QPoint& pixel) const
{
    const double s = scale();
    return QRectF(area()).center() + (QPointF(pixel) + QPointF(0.5, 0.5) - center_) * s;
}

QRect DepthView::barRect() const
{
    const QRect a = area();
    const int top = height() - kMargin - kStripHeight + 6;
    return QRect(a.left(), top, std::max(1, a.width()), kBarHeight);
}

float DepthView::depthAt(int u, int v) const
{
    if (depth_.empty() || u < 0 || v < 0 || u >= depth_.cols || v >= depth_.rows)
        return 0.f;
    const float d = depth_.at<float>(v, u);
    if (kind_ == Kind::Signed)
        return std::isfinite(d) ? d : 0.f;
    return validDepth(d) ? d : 0.f;
}

QString DepthView::formatValue(int u, int v, float depthMm)
{
    if (depthMm > 0)
        return QStringLiteral("%1, %2: %3 mm").arg(u).arg(v).arg(double(depthMm), 0, 'f', 0);
    return tr("%1, %2: no depth").arg(u).arg(v);
}

QString DepthView::formatSigned(int u, int v, float valueMm, bool valid)
{
    if (!valid)
        return tr("%1, %2: no value").arg(u).arg(v);
    return QStringLiteral("%1, %2: %3%4 mm")
        .arg(u)
        .arg(v)
        .arg(valueMm >= 0 ? QStringLiteral("+") : QString())
        .arg(double(valueMm), 0, 'f', 1);
}

// ---- events --------------------------------------------------------------------------------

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
    if (kind_ == Kind::Signed) {
        const bool ok = valid_.empty() || valid_.at<std::uint8_t>(p.y(), p.x()) != 0;
        hoverText_ = formatSigned(p.x(), p.y(), d, ok);
    } else {
        hoverText_ = formatValue(p.x(), p.y(), d);
    }
    update(barRect().adjusted(-kMargin, -4, kMargin, kStripHeight));
    Q_EMIT hovered(p.x(), p.y(), d);
}

void DepthView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton) {
        pressPos_ = event->position();
        lastDragPos_ = pressPos_;
        dragged_ = false;
    }
    QWidget::mousePressEvent(event);
}

void DepthView::mouseMoveEvent(QMouseEvent* event)
{
    if ((event->buttons() & Qt::LeftButton) && pressPos_.x() >= 0) {
        const QPointF delta = event->position() - lastDragPos_;
        if (!dragged_ && (event->position() - pressPos_).manhattanLength() > 3)
            dragged_ = true;
        if (dragged_ && zoom_ > 1.0 && scale() > 0) {
            center_ -= delta / scale();
            clampView();
            update();
            Q_EMIT viewChanged(zoom_, center_);
        }
        lastDragPos_ = event->position();
    }
    updateHover(event->position());
    QWidget::mouseMoveEvent(event);
}

void DepthView::mouseReleaseEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton && pressPos_.x() >= 0) {
        if (!dragged_) {
            const QPoint p = pixelAt(event->position());
            if (p.x() >= 0)
                Q_EMIT pixelClicked(p.x(), p.y());
        }
        pressPos_ = {-1, -1};
    }
    QWidget::mouseReleaseEvent(event);
}

void DepthView::mouseDoubleClickEvent(QMouseEvent* event)
{
    resetView();
    Q_EMIT viewChanged(zoom_, center_);
    event->accept();
}

void DepthView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0)
        zoomAt(event->position(), std::pow(1.25, steps));
    event->accept();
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
        p.drawText(rect(), Qt::AlignCenter, title_.isEmpty() ? tr("No image") : tr("%1: no image").arg(title_));
        return;
    }
    p.save();
    p.setClipRect(area());
    p.setRenderHint(QPainter::SmoothPixmapTransform, false); // crisp pixels when zoomed
    p.drawImage(img, composed_);
    if (marker_.x() >= 0) {
        const QPointF m = widgetPosOf(marker_);
        p.setRenderHint(QPainter::Antialiasing);
        for (const auto& [colour, w] : {std::pair{QColor(0, 0, 0), 3.0}, std::pair{QColor(255, 0, 255), 1.5}}) {
            p.setPen(QPen(colour, w));
            p.drawEllipse(m, 7.0, 7.0);
            p.drawLine(m + QPointF(-13, 0), m + QPointF(-4, 0));
            p.drawLine(m + QPointF(4, 0), m + QPointF(13, 0));
            p.drawLine(m + QPointF(0, -13), m + QPointF(0, -4));
            p.drawLine(m + QPointF(0, 4), m + QPointF(0, 13));
        }
    }
    p.restore();
    if (!title_.isEmpty()) {
        const QString text = zoom_ > 1.0 ? QStringLiteral("%1  \u00d7%2").arg(title_).arg(zoom_, 0, 'f', 1) : title_;
        const QRect box = p.fontMetrics().boundingRect(text).adjusted(-5, -3, 5, 3);
        const QRect at(area().topLeft() + QPoint(4, 4), box.size());
        p.fillRect(at, QColor(0, 0, 0, 150));
        p.setPen(Qt::white);
        p.drawText(at, Qt::AlignCenter, text);
    }

    // Colour bar with the range.
    const QRect bar = barRect();
    const ColorMap barMap = kind_ == Kind::Signed ? ColorMap::Diverging : map_;
    QLinearGradient gradient(bar.topLeft(), bar.topRight());
    for (int i = 0; i <= 16; ++i)
        gradient.setColorAt(i / 16.0, QColor::fromRgb(mapColor(barMap, float(i) / 16.f)));
    p.fillRect(bar, gradient);
    p.setPen(QColor(120, 120, 120));
    p.drawRect(bar.adjusted(0, 0, -1, -1));

    p.setPen(QColor(220, 220, 220));
    const QRect labels(bar.left(), bar.bottom() + 2, bar.width(), kStripHeight - kBarHeight - 8);
    if (range_.valid()) {
        const int digits = kind_ == Kind::Signed ? 1 : 0;
        p.drawText(labels, Qt::AlignLeft | Qt::AlignTop,
                   QStringLiteral("%1 mm").arg(double(range_.minMm), 0, 'f', digits));
        p.drawText(labels, Qt::AlignRight | Qt::AlignTop,
                   QStringLiteral("%1%2 mm").arg(kind_ == Kind::Signed ? QStringLiteral("+") : QString())
                       .arg(double(range_.maxMm), 0, 'f', digits));
    }
    if (!hoverText_.isEmpty()) {
        p.drawText(labels, Qt::AlignHCenter | Qt::AlignTop, hoverText_);
        const float d = depthAt(hoverPixel_.x(), hoverPixel_.y());
        if ((d != 0 || kind_ == Kind::Signed) && range_.valid()) {
            const double t = std::clamp((d - range_.minMm) / (range_.maxMm - range_.minMm), 0.f, 1.f);
            const int x = bar.left() + int(t * (bar.width() - 1));
            p.setPen(QPen(Qt::white, 2));
            p.drawLine(x, bar.top() - 3, x, bar.bottom() + 1);
        }
    }
}

} // namespace tofmpi::gui
