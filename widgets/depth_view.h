#pragma once
/// @file depth_view.h
/// A colour-mapped image of depth (CV_32FC1 mm, 0 = invalid) or of a signed difference (mm),
/// with a colour bar and its range, the value under the cursor, zoom (wheel, around the cursor)
/// and pan (left drag), up to three mask overlays (loose inliers, tight inliers, changed
/// pixels...), a marked pixel (crosshair) and a title. The zoom and pan are kept when a new
/// image of the same size is set, and can be linked between views (viewChanged / setView).

#include "color_maps.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QWidget>

#include <opencv2/core/mat.hpp>

#include <array>
#include <vector>

namespace tofmpi::gui {

/// A value interval in millimetres; empty (min = max = 0) when unknown.
struct DepthRange {
    float minMm = 0, maxMm = 0;
    bool valid() const { return maxMm > minMm; }
};

/// Colour of `depthMm` in `range` (invalidDepthColor for depth <= 0 or NaN).
QRgb depthColor(float depthMm, const DepthRange& range, ColorMap map = ColorMap::Turbo);

/// The lowPercent .. highPercent percentiles of the valid (finite, > 0) values of a CV_32FC1
/// image; an empty range when there is none. A constant image gives [v - 1, v + 1].
DepthRange robustDepthRange(const cv::Mat& depthMm, double lowPercent = 1.0,
                            double highPercent = 99.0);
/// Robust range of a list of values (reordered in place).
DepthRange robustRange(std::vector<float>& values, double lowPercent = 1.0,
                       double highPercent = 99.0);
/// The colour-mapped image (Format_RGB32) of a CV_32FC1 depth image.
QImage colorizeDepth(const cv::Mat& depthMm, const DepthRange& range,
                     ColorMap map = ColorMap::Turbo);
/// The diverging image of a CV_32FC1 signed image over [-limitMm, +limitMm]; pixels where
/// `valid` (CV_8UC1, optional) is 0 get invalidDepthColor.
QImage colorizeSigned(const cv::Mat& valuesMm, float limitMm, const cv::Mat& valid = {});

class DepthView : public QWidget {
    Q_OBJECT
public:
    enum class Kind { Depth, Signed };
    static constexpr int kOverlays = 3;

    explicit DepthView(QWidget* parent = nullptr);

    /// Shows a CV_32FC1 (or CV_16UC1) depth image in mm; the colour range is its robust range
    /// unless a fixed range was set. Re-emits hovered() if the cursor is over the image.
    void setDepth(const cv::Mat& depthMm);
    /// Same with a fixed colour range (as setFixedRange, in one recolouring).
    void setDepth(const cv::Mat& depthMm, const DepthRange& fixedRange);
    /// Shows a signed CV_32FC1 image (mm) with the diverging map over +-limitMm (<= 0: the
    /// 99th percentile of |value| over the valid pixels, at least 1 mm). `valid` marks the
    /// pixels that have a value (others are drawn as invalid).
    void setSigned(const cv::Mat& valuesMm, float limitMm = 0, const cv::Mat& valid = {});
    void clear();
    /// Fixes the colour range of depth images (an invalid range returns to the robust range).
    void setFixedRange(const DepthRange& range);
    void setColorMap(ColorMap map);
    ColorMap colorMap() const { return map_; }
    Kind kind() const { return kind_; }
    /// Text drawn in the top-left corner of the image ("Raw", "Ground truth"...).
    void setTitle(const QString& title);
    QString title() const { return title_; }

    /// Overlay `layer` (0..kOverlays-1): `mask` (CV_8UC1, non-zero = on, the image's size)
    /// tinted with `color` (its alpha is the opacity) over the image, which is drawn in dimmed
    /// grey while any overlay is shown. An empty mask removes the layer.
    void setOverlay(int layer, const cv::Mat& mask, const QColor& color);
    void setOverlayVisible(int layer, bool visible);
    bool overlayVisible(int layer) const;
    /// Number of pixels of an overlay layer (0 without one).
    int overlayPixels(int layer) const;

    /// Marks a pixel with a crosshair ((-1, -1) removes it).
    void setMarker(const QPoint& pixel);
    QPoint marker() const { return marker_; }

    /// Zoom (1 = the whole image fits) and the image point at the centre of the view.
    double zoom() const { return zoom_; }
    QPointF viewCenter() const { return center_; }
    /// Sets zoom and centre without emitting viewChanged (for linked views).
    void setView(double zoom, const QPointF& center);
    /// Zooms by `factor` keeping the image point under `widgetPos` in place.
    void zoomAt(const QPointF& widgetPos, double factor);
    void resetView();

    const cv::Mat& depth() const { return depth_; }
    DepthRange range() const { return range_; }
    /// The colour-mapped image at the image's resolution (without overlays).
    const QImage& image() const { return image_; }
    /// The image as drawn (with overlays), at the image's resolution.
    const QImage& composed() const { return composed_; }
    /// Where the whole image is drawn, in widget coordinates (may exceed the widget when
    /// zoomed; empty without an image).
    QRect imageRect() const;
    /// Pixel (u, v) under a widget position, or (-1, -1) outside the image.
    QPoint pixelAt(const QPointF& widgetPos) const;
    /// Widget position of the centre of pixel (u, v).
    QPointF widgetPosOf(const QPoint& pixel) const;
    /// Value in mm at a pixel; 0 for invalid pixels or outside the image.
    float depthAt(int u, int v) const;
    /// The text shown for the hovered pixel ("u, v: 1234 mm"), empty when not hovering.
    QString hoverText() const { return hoverText_; }

    QSize sizeHint() const override { return {480, 420}; }
    QSize minimumSizeHint() const override { return {160, 160}; }

    /// "u, v: 1234 mm" or "u, v: no depth".
    static QString formatValue(int u, int v, float depthMm);
    /// "u, v: +12.3 mm" or "u, v: no value".
    static QString formatSigned(int u, int v, float valueMm, bool valid);

Q_SIGNALS:
    /// The cursor is over pixel (u, v) whose value is valueMm (0 = invalid depth).
    void hovered(int u, int v, float valueMm);
    /// The cursor left the image.
    void hoverLeft();
    /// A click (press and release without dragging) on pixel (u, v).
    void pixelClicked(int u, int v);
    /// The user zoomed or panned.
    void viewChanged(double zoom, const QPointF& center);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    struct Overlay {
        cv::Mat mask;
        QColor color;
        bool visible = true;
        int pixels = 0;
    };
    QRect area() const;
    QRect barRect() const;
    double scale() const;
    void recolor();
    void compose();
    void clampView();
    void updateHover(const QPointF& pos);

    Kind kind_ = Kind::Depth;
    ColorMap map_ = ColorMap::Turbo;
    cv::Mat depth_;
    cv::Mat valid_;
    float signedLimit_ = 0;
    QImage image_, composed_;
    DepthRange range_;
    DepthRange fixedRange_;
    std::array<Overlay, kOverlays> overlays_;
    QString title_;
    QPoint marker_{-1, -1};
    double zoom_ = 1.0;
    QPointF center_{-1, -1};
    QPointF pressPos_{-1, -1}, lastDragPos_;
    bool dragged_ = false;
    QPointF hoverPos_{-1, -1};
    QPoint hoverPixel_{-1, -1};
    QString hoverText_;
};

} // namespace tofmpi::gui
