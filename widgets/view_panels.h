#pragma once
/// @file view_panels.h
/// The two halves of the studio's centre: the 2D panel (raw depth and, beside it or toggled
/// with it, the ground truth, the correction or a difference image, and optionally a third view
/// with the correction; colour map; overlays of loose inliers,
/// tight inliers and changed pixels; linked zoom and pan) and the 3D panel (the cloud view with
/// its show / colour / planes controls).

#include "cloud_view.h"
#include "depth_view.h"

#include "groundtruth/groundtruth.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QSplitter;
class QLabel;

namespace tofmpi::gui {

class DepthPanel : public QWidget {
    Q_OBJECT
public:
    enum Overlay { LooseOverlay = 0, TightOverlay = 1, ChangedOverlay = 2 };
    enum class Right { GroundTruth, Difference, Corrected, CorrectedMinusRaw, CorrectedMinusGt, MpiBias };

    explicit DepthPanel(QWidget* parent = nullptr);

    /// A new frame's raw depth (CV_32FC1 mm); removes the previous ground truth.
    void setRaw(const cv::Mat& depthMm);
    /// The ground truth of the shown frame.
    void setResult(const tofmpi::GroundTruthResult& result);
    void clearResult();
    /// The correction model's output for the shown frame (CV_32FC1 mm).
    void setCorrected(const cv::Mat& correctedMm);
    void clearCorrected();
    bool hasCorrected() const { return !corrected_.empty(); }
    void clear();

    void setRight(Right right);
    Right right() const { return right_; }
    /// Side by side (true) or one view toggled between raw and the right content.
    void setSideBySide(bool on);
    bool sideBySide() const { return sideBySide_; }
    /// Single view: shows the raw (false) or the right content (true).
    void setShowingRight(bool right);
    bool showingRight() const { return showingRight_; }
    void toggleRawAndRight() { setShowingRight(!showingRight_); }
    void setOverlayVisible(Overlay overlay, bool visible);
    bool overlayVisible(Overlay overlay) const;
    void setColorMap(ColorMap map);
    ColorMap colorMap() const;
    /// Marks a pixel in both views ((-1, -1) removes the mark).
    void setMarker(const QPoint& pixel);

    /// Comparing two models: the three views show model A's correction (the one set with
    /// setCorrected) | model B's | A - B, side by side, colours over the raw depth's range;
    /// off, the views show what they showed before.
    void setCompareMode(bool on, const QString& nameA = {}, const QString& nameB = {});
    bool compareMode() const { return compare_; }
    /// Model B's correction of the shown frame (CV_32FC1 mm).
    void setCompared(const cv::Mat& correctedMm);
    void clearCompared();
    bool hasCompared() const { return !compared_.empty(); }

    /// The raw depth of the shown frame, whatever the views show (compare mode shows model A
    /// in the raw view); 0 outside the image.
    float rawDepthAt(int u, int v) const;

    DepthView* rawView() const { return raw_; }
    DepthView* rightView() const { return rightView_; }
    /// The third view (raw | second view | corrected), shown side by side when asked for.
    DepthView* thirdView() const { return third_; }
    void setThirdVisible(bool on);
    bool thirdVisible() const;
    QComboBox* rightCombo() const { return rightCombo_; }
    /// How the views lie: side by side, or stacked when that shows the images larger (the
    /// panel taller than the images' aspect); follows the panel's size and the frame's.
    Qt::Orientation viewsOrientation() const;
    /// The arrangement of `views` views of `image` in `area` that shows the images larger,
    /// with the scale they get (each view has ~36 px of colour bar below its image).
    struct Arrangement {
        Qt::Orientation orientation = Qt::Horizontal;
        double scale = 0;
    };
    static Arrangement bestArrangement(QSizeF area, QSize image, int views);
    /// The views' area, and how many are shown.
    QSize viewsArea() const;
    int shownViews() const;
    /// Of the views shown, the smallest share of its area the image fills (0 without one).
    double imageFill() const;

    /// Overlay colours.
    static QColor overlayColor(Overlay overlay);

Q_SIGNALS:
    /// `signedValue`: the view hovered shows a difference (mm, signed), not a depth.
    void hovered(int u, int v, float valueMm, bool signedValue);
    void hoverLeft();
    void pixelClicked(int u, int v);
    void colorMapChanged(tofmpi::gui::ColorMap map);

private:
    void showRight();
    void showThird();
    void showCompare();
    void applyOverlays();
    void updateVisibility();
    void updateOrientation();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    QSplitter* views_ = nullptr;
    DepthView* raw_ = nullptr;
    DepthView* rightView_ = nullptr;
    DepthView* third_ = nullptr;
    QCheckBox* thirdBox_ = nullptr;
    QComboBox* mapCombo_ = nullptr;
    QComboBox* rightCombo_ = nullptr;
    QCheckBox* sideBySideBox_ = nullptr;
    QCheckBox* overlayBoxes_[3] = {};
    cv::Mat rawDepth_; ///< the raw view's depth (in compare mode the raw view shows model A)
    DepthRange rawRange_;
    cv::Mat gtDepth_, correction_, valid_, corrected_, compared_;
    cv::Mat overlayMasks_[3]; ///< loose, tight and changed of the shown ground truth
    bool compare_ = false;
    bool sideBySideBeforeCompare_ = true;
    QString nameA_, nameB_;
    cv::Mat mpiBias_, mpiValid_; ///< the physical mode's estimated multipath (mm) and where it is set
    Right right_ = Right::GroundTruth;
    bool sideBySide_ = true;
    bool showingRight_ = false;
    bool hasResult_ = false;
};

/// The 3D half: the cloud view (raw, ground truth or both) and, beside it on demand, the
/// correction model's cloud in a second view with the same camera (linked: turning, zooming or
/// resetting one moves both).
class CloudPanel : public QWidget {
    Q_OBJECT
public:
    explicit CloudPanel(QWidget* parent = nullptr);
    CloudView* view() const { return view_; }
    CloudView* correctedView() const { return corrected_; }
    QComboBox* showCombo() const { return showCombo_; }
    QComboBox* colorCombo() const { return colorCombo_; }
    QCheckBox* besideBox() const { return besideBox_; }
    /// Cycles Raw -> Ground truth -> Both.
    void cycleShow();
    /// The corrected cloud of the shown frame, coloured over the raw cloud's range.
    void setCorrectedCloud(const tofmpi::PointCloud& cloud, tofmpi::DepthKind colourBy, const DepthRange& range);
    void clearCorrected();
    /// Shows the corrected view beside the main one.
    void setCorrectedBeside(bool on);
    bool correctedBeside() const;
    /// Comparing two models: model B's cloud in a third view, beside model A's (the corrected
    /// view, shown too), the three cameras linked.
    CloudView* comparedView() const { return compared_; }
    void setComparedCloud(const tofmpi::PointCloud& cloud, tofmpi::DepthKind colourBy, const DepthRange& range);
    void clearCompared();
    void setCompareVisible(bool on);
    /// The captions above the corrected and compared views ("" restores "Corrected (model)").
    void setCaptions(const QString& corrected, const QString& compared);
    QString correctedCaption() const;
    QString comparedCaption() const;

private:
    void followCamera(CloudView* from);
    CloudView* view_ = nullptr;
    CloudView* corrected_ = nullptr;
    CloudView* compared_ = nullptr;
    QWidget* correctedBox_ = nullptr; ///< the corrected view under its caption
    QWidget* comparedBox_ = nullptr;
    QLabel* correctedCaption_ = nullptr;
    QLabel* comparedCaption_ = nullptr;
    QComboBox* showCombo_ = nullptr;
    QComboBox* colorCombo_ = nullptr;
    QCheckBox* planesBox_ = nullptr;
    QCheckBox* besideBox_ = nullptr;
    std::array<double, 10> lastPose_{};
    bool besideBeforeCompare_ = false;
};

} // namespace tofmpi::gui
