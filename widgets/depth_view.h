#pragma once
/// @file depth_view.h
/// A colour-mapped depth image (CV_32FC1 mm, 0 = invalid) that keeps its aspect ratio, draws a
/// colour bar with its millimetre range, and reports the value under the cursor. Also the
/// colour map shared by the 2D and 3D views.

#include <QImage>
#include <QPointF>
#include <QWidget>

#include <opencv2/core/mat.hpp>

#include <vector>

namespace tofmpi::gui {

/// A depth interval in millimetres; empty (min = max = 0) when unknown.
struct DepthRange {
    float minMm = 0, maxMm = 0;
    bool valid() const { return maxMm > minMm; }
};

/// Turbo colour map (Google AI, 2019) from its published degree-5 polynomial approximation;
/// t is clamped to [0, 1], 0 = dark blue (near), 1 = dark red (far).
QRgb turboColor(float t);
/// A 256-entry table of turboColor.
const QRgb* turboTable();
/// Colour of invalid pixels (no measurement).
inline QRgb invalidDepthColor() { return qRgb(64, 64, 64); }
/// Colour of `depthMm` in `range` (invalidDepthColor for depth <= 0 or NaN).
QRgb depthColor(float depthMm, const DepthRange& range);

/// The lowPercent .. highPercent percentiles of the valid (finite, > 0) values of a CV_32FC1
/// image; an empty range when there is none. A constant image gives [v - 1, v + 1].
DepthRange robustDepthRange(const cv::Mat& depthMm, double lowPercent = 1.0,
                            double highPercent = 99.0);
/// Robust range of a list of values (reordered in place).
DepthRange robustRange(std::vector<float>& values, double lowPercent = 1.0,
                       double highPercent = 99.0);
/// The colour-mapped image (Format_RGB32) of a CV_32FC1 depth image.
QImage colorizeDepth(const cv::Mat& depthMm, const DepthRange& range);

class DepthView : public QWidget {
    Q_OBJECT
public:
    explicit DepthView(QWidget* parent = nullptr);

    /// Shows a CV_32FC1 (or CV_16UC1) depth image in mm; the colour range is its robust range
    /// unless a fixed range was set. Re-emits hovered() if the cursor is over the image.
    void setDepth(const cv::Mat& depthMm);
    void clear();
    /// Fixes the colour range (an invalid range returns to the automatic robust range).
    void setFixedRange(const DepthRange& range);

    const cv::Mat& depth() const { return depth_; }
    DepthRange range() const { return range_; }
    /// The colour-mapped image at the depth image's resolution.
    const QImage& image() const { return image_; }
    /// Where the image is drawn, in widget coordinates (empty without an image).
    QRect imageRect() const;
    /// Pixel (u, v) under a widget position, or (-1, -1) outside the image.
    QPoint pixelAt(const QPointF& widgetPos) const;
    /// Depth in mm at a pixel; 0 for invalid pixels or outside the image.
    float depthAt(int u, int v) const;
    /// The text shown for the hovered pixel ("u, v: 1234 mm"), empty when not hovering.
    QString hoverText() const { return hoverText_; }

    QSize sizeHint() const override { return {640, 520}; }
    QSize minimumSizeHint() const override { return {160, 160}; }

    /// "u, v: 1234 mm" or "u, v: no depth".
    static QString formatValue(int u, int v, float depthMm);

Q_SIGNALS:
    /// The cursor is over pixel (u, v) whose depth is depthMm (0 = invalid).
    void hovered(int u, int v, float depthMm);
    /// The cursor left the image.
    void hoverLeft();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    QRect barRect() const;
    void updateHover(const QPointF& pos);

    cv::Mat depth_;
    QImage image_;
    DepthRange range_;
    DepthRange fixedRange_;
    QPointF hoverPos_{-1, -1};
    QPoint hoverPixel_{-1, -1};
    QString hoverText_;
};

} // namespace tofmpi::gui
