#pragma once
/// @file cloud_view.h
/// The 3D view of a frame: the raw organized cloud (metres, NaN invalid) and, once computed,
/// its ground-truth cloud, shown alone or together (the ground-truth floor over the raw cloud),
/// coloured by depth (the depth view's colour map) or by inlier class, with the fitted loose
/// and tight planes drawn as translucent patches over the floor and the floor's up axis as an
/// arrow standing on it. The pixel hovered in 2D can
/// be marked; a click on a point emits its pixel (linked selection). The camera looks from
/// above and behind the sensor down at the floor, is set for the first cloud (and on resetCamera()) only, and so
/// is kept while stepping frames. Point, colour and cell arrays are updated in place. When the view shows two or more
/// points per screen pixel each way - or about one, when the renderer is slow (software OpenGL
/// taking over 30 ms for every point) - only every N-th row and column of the cloud is drawn,
/// N chosen so that the drawn points lie about one (slow: about a pixel and a half) screen pixel
/// apart (nearly the same picture at 1/N^2 of the render time; N at most 4).

#include "color_maps.h"
#include "depth_view.h"
#include "vtk_view_widget.h"

#include "geometry/camera.h"
#include "geometry/cloud.h"
#include "groundtruth/plane.h"

#include <QColor>
#include <QPoint>

#include <opencv2/core/mat.hpp>

#include <vtkSmartPointer.h>

#include <array>
#include <memory>
#include <vector>

class vtkActor;
class vtkAxesActor;
class vtkPlaneSource;
class vtkPolyData;

namespace tofmpi::gui {

/// Inlier classes of the ground truth (values of the label image given to setGroundTruth).
enum PointClass : std::uint8_t {
    kClassOther = 0, ///< not part of the floor
    kClassLoose = 1, ///< loose inlier that was not rectified
    kClassFloor = 2, ///< rectified onto the tight plane
    kClassTight = 3, ///< tight inlier (rectified too)
};
/// Display colour of a class.
QRgb pointClassColor(PointClass c);

/// Value at `percent` of a list (reordered in place); `fallback` when empty.
float samplePercentile(std::vector<float>& v, double percent, float fallback);

/// A rectangle on a plane: origin and two edge end points (metres, camera frame).
struct PlanePatch {
    Eigen::Vector3f origin, point1, point2;
    QColor color;
    bool valid = false;
    float bandM = 0; ///< half the inlier band (the stage's threshold, m): outlined on both sides; 0: none
};
/// The patch of `plane` covering the 2nd-98th percentile extent of the cloud's points where
/// `mask` (CV_8UC1, the cloud's size) is set; invalid when fewer than 10 points.
PlanePatch planePatch(const tofmpi::Plane& plane, const tofmpi::PointCloud& cloud,
                      const cv::Mat& mask, const QColor& color);

/// The floor's up axis drawn as an arrow from `base` to `tip` (metres, camera frame).
struct AxisArrow {
    Eigen::Vector3f base{0, 0, 0}, tip{0, 0, 0};
    bool valid = false;
};
/// The arrow of `upAxis` standing on the floor point of `cloud` (where `floorMask` is set)
/// nearest the centre of the `floor` patch, so that no object in front hides its foot, a third
/// of the patch's shorter side long (0.1-1 m); invalid when the patch is invalid, the axis is
/// zero or no floor point is valid.
AxisArrow floorAxisArrow(const PlanePatch& floor, const Eigen::Vector3d& upAxis, const tofmpi::PointCloud& cloud,
                         const cv::Mat& floorMask);

class AxisArrowProp;

class CloudView : public VtkViewWidget {
    Q_OBJECT
public:
    enum class Show { Raw, GroundTruth, Both };
    enum class ColorBy { Depth, Class, Multipath, Correction };

    explicit CloudView(QWidget* parent = nullptr);
    ~CloudView() override;

    /// Shows the valid points of the raw `cloud`, coloured by their depth of kind `colourBy`
    /// over `range` (mm; invalid: the cloud's own 1st-99th percentile range). Removes the
    /// ground truth of the previous frame. Schedules a repaint.
    void setCloud(const tofmpi::PointCloud& cloud,
                  tofmpi::DepthKind colourBy = tofmpi::DepthKind::Z,
                  const DepthRange& range = {});
    /// The ground-truth cloud of the same frame with its per-pixel PointClass labels
    /// (CV_8UC1, the cloud's size) and the plane patches to draw. Renders again only when
    /// the ground truth is visible (groundTruthVisible()).
    /// `axis`, when valid, is the floor's up axis the engine used, drawn with the planes.
    void setGroundTruth(const tofmpi::PointCloud& cloud, const cv::Mat& labels,
                        const std::vector<PlanePatch>& planes, const AxisArrow& axis = {});
    void clearGroundTruth();
    /// The physical mode's estimated multipath of the frame (CV_32FC1 mm per pixel, 0 where
    /// none; empty: none), drawn on both clouds in ColorBy::Multipath (0 to its 99th percentile).
    void setMultipath(const cv::Mat& biasMm);
    /// The ground truth's correction of the frame (GT - raw, CV_32FC1 mm per pixel, 0 where
    /// unchanged), drawn on both clouds in ColorBy::Correction on the diverging map, symmetric
    /// to its 99th percentile of |correction|; unchanged pixels stay dim grey. Cleared with the
    /// ground truth.
    void setCorrection(const cv::Mat& correctionMm);
    /// The map's half range (mm): |correction| at the 99th percentile (0: no correction).
    float correctionRange() const { return correction_.empty() ? 0.f : correctionTop_; }
    /// Removes everything.
    void clear();

    void setShowMode(Show show);
    Show showMode() const { return show_; }
    void setColorBy(ColorBy by);
    ColorBy colorBy() const { return colorBy_; }
    void setColorMap(ColorMap map);
    void setPlanesVisible(bool visible);
    bool planesVisible() const { return planesVisible_; }
    bool hasGroundTruth() const;
    /// Whether the ground truth changes the picture: shown, or colouring the raw points.
    bool groundTruthVisible() const;

    /// Marks the point of pixel (u, v) of the shown cloud ((-1, -1) removes the mark).
    void setMarker(const QPoint& pixel);
    QPoint marker() const { return marker_; }
    /// The pixel of the shown point nearest to the ray through `widgetPos` (within a few
    /// screen pixels), or (-1, -1).
    QPoint pickPixel(const QPointF& widgetPos);

    /// Number of raw points shown (the valid points of the last cloud).
    std::size_t pointCount() const;
    /// Points drawn by the last render (fewer than pointCount() when the view shows more
    /// points than it has pixels: every N-th row and column is then drawn).
    std::size_t drawnPointCount() const;
    /// N: every N-th row and column is drawn (1: every point).
    int levelOfDetail() const { return lod_; }
    /// Thinning out dense views (on by default); off draws every point at every magnification.
    void setAdaptiveDetail(bool on);
    bool adaptiveDetail() const { return adaptiveDetail_; }
    /// Number of ground-truth points in the scene (0 when none or hidden).
    std::size_t groundTruthPointCount() const;
    /// Plane patches currently in the scene and visible.
    int visiblePlaneCount() const;
    /// Patches whose inlier band is outlined (both sides).
    int visibleBandCount() const;
    static constexpr int kPatches = 2; ///< the loose and the tight plane
    /// The floor axis arrow of the ground truth when it is drawn (else an invalid one).
    AxisArrow visibleFloorAxis() const;
    /// Colour range of the last cloud, mm.
    DepthRange colorRange() const { return colorRange_; }
    /// Milliseconds the last setCloud() / setGroundTruth() took (array updates, not rendering).
    double lastUpdateMs() const { return lastUpdateMs_; }

    /// Smallest point size in pixels (default 2). Points grow when the view magnifies the
    /// cloud beyond one point per pixel, so that they stay closed surfaces without gaps.
    void setPointSize(float pixels);
    float pointSize() const { return basePointSize_; }
    /// The point size used by the last render.
    float renderedPointSize() const;
    void setBackground(const QColor& color);
    QColor background() const { return background_; }
    void setAxesVisible(bool visible);
    /// Makes this view use `leader`'s camera (the same vtkCamera): both show the scene from the
    /// same viewpoint, and only the leader frames a new cloud. Renders of either view that
    /// moved the camera are followed by a render of the other (see CloudPanel).
    void shareCameraOf(CloudView* leader);
    bool followsCamera() const { return follower_; }
    /// Position, focal point, view-up and view angle of the camera (not the clipping range).
    std::array<double, 10> cameraPose() const;

    QSize sizeHint() const override { return {560, 480}; }
    QSize minimumSizeHint() const override { return {160, 160}; }

public:
    static constexpr double kResetElevationDeg = 30.0;

public Q_SLOTS:
    /// The opening view: oblique, from above and behind the sensor (kResetElevationDeg over
    /// its axis, -Y up), looking down at the lower middle of the cloud where a floor is, with a
    /// field of view that frames the current cloud (applied at the next paint, when the
    /// widget's size is known).
    void resetCamera();

Q_SIGNALS:
    /// A click (no drag) picked the point of pixel (u, v).
    void pointPicked(int u, int v);

protected:
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

private:
    struct Layer;
    void recolorLayers();
    void fillLayer(Layer& layer, const tofmpi::PointCloud& cloud, bool floorOnly);
    void colorLayer(Layer& layer, bool groundTruth);
    void updateVisibility();
    void updateMarker();
    void applyCameraReset();
    void syncAxesCamera();
    void updatePointSize();

    std::unique_ptr<Layer> raw_, gt_;
    tofmpi::PointCloud rawCloud_, gtCloud_; ///< the full clouds (the layers hold the drawn points)
    std::size_t rawValid_ = 0;
    cv::Mat labels_;
    cv::Mat multipath_;       ///< CV_32FC1 mm, the physical mode's estimate (or empty)
    float multipathTop_ = 1;  ///< its 99th percentile: the colour map's top
    cv::Mat correction_;      ///< CV_32FC1 mm, GT - raw (or empty)
    float correctionTop_ = 1; ///< 99th percentile of |correction|
    std::vector<vtkSmartPointer<vtkPlaneSource>> planeSources_;
    std::vector<vtkSmartPointer<vtkActor>> planeActors_;
    std::vector<bool> planeValid_;
    std::unique_ptr<AxisArrowProp> axisArrow_;
    vtkSmartPointer<vtkPolyData> markerData_;
    vtkSmartPointer<vtkActor> markerActor_;
    vtkSmartPointer<vtkRenderer> axesRenderer_;
    vtkSmartPointer<vtkAxesActor> axes_;

    Show show_ = Show::Raw;
    ColorBy colorBy_ = ColorBy::Depth;
    ColorMap map_ = ColorMap::Turbo;
    tofmpi::DepthKind depthKind_ = tofmpi::DepthKind::Z;
    bool planesVisible_ = true;
    QPoint marker_{-1, -1};
    QPointF pressPos_{-1, -1};
    DepthRange colorRange_;
    double lastUpdateMs_ = 0;
    QColor background_{28, 28, 34};

    bool hadCloud_ = false;
    bool resetPending_ = false;
    bool follower_ = false;
    // What the camera reset frames: tan of the half angles (x / z, y / z) and the median Z.
    double tanHalfX_ = 0.6, tanHalfY_ = 0.45, medianZ_ = 2.0;
    double lowerTan_ = 0.2; ///< y / z towards the lower part of the cloud (where a floor is)
    int cloudRows_ = 0;      ///< height of the last organized cloud (its angular resolution)
    int cloudColumns_ = 0;
    int lod_ = 1;            ///< every lod_-th row and column drawn (1: every point)
    double msPerPoint_ = 0;  ///< render time per drawn point, from the last render
    bool adaptiveDetail_ = true;
    float basePointSize_ = 2.f;
};

} // namespace tofmpi::gui
