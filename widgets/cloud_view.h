#pragma once
/// @file cloud_view.h
/// The 3D view of an organized point cloud (metres, NaN invalid): valid points drawn as
/// vertices coloured by depth with the same Turbo map as the depth view, seen from the sensor
/// origin along +Z with -Y up (OpenCV camera convention: +Y is down). The camera is set for the
/// first cloud (and on resetCamera()) only, so that the user's view is kept while stepping
/// frames. Point, colour and cell arrays are updated in place.

#include "depth_view.h"
#include "vtk_view_widget.h"

#include "geometry/camera.h"
#include "geometry/cloud.h"

#include <QColor>

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkAxesActor;
class vtkCellArray;
class vtkFloatArray;
class vtkTypeInt64Array;
class vtkPoints;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkUnsignedCharArray;

namespace tofmpi::gui {

class CloudView : public VtkViewWidget {
    Q_OBJECT
public:
    explicit CloudView(QWidget* parent = nullptr);
    ~CloudView() override;

    /// Shows the valid points of `cloud`, coloured by their depth of kind `colourBy` (Z or
    /// radial, as the depth image stores it) over `range` (mm; an invalid range means the
    /// cloud's own 1st-99th percentile range). Schedules a repaint.
    void setCloud(const tofmpi::PointCloud& cloud,
                  tofmpi::DepthKind colourBy = tofmpi::DepthKind::Z,
                  const DepthRange& range = {});
    /// Removes the points.
    void clear();

    /// Number of points shown (the valid points of the last cloud).
    std::size_t pointCount() const { return pointCount_; }
    /// Colour range of the last cloud, mm.
    DepthRange colorRange() const { return colorRange_; }
    /// Milliseconds the last setCloud() took (array updates, not rendering).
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

    QSize sizeHint() const override { return {640, 520}; }
    QSize minimumSizeHint() const override { return {160, 160}; }

public Q_SLOTS:
    /// Looks from the sensor origin along +Z, -Y up, with a field of view that frames the
    /// current cloud (applied at the next paint, when the widget's size is known).
    void resetCamera();

protected:
    void paintGL() override;

private:
    void applyCameraReset();
    void syncAxesCamera();
    void updatePointSize();

    vtkSmartPointer<vtkPoints> points_;
    vtkSmartPointer<vtkFloatArray> xyz_;
    vtkSmartPointer<vtkUnsignedCharArray> colors_;
    vtkSmartPointer<vtkTypeInt64Array> offsets_;
    vtkSmartPointer<vtkTypeInt64Array> connectivity_;
    vtkSmartPointer<vtkCellArray> verts_;
    vtkSmartPointer<vtkPolyData> polyData_;
    vtkSmartPointer<vtkPolyDataMapper> mapper_;
    vtkSmartPointer<vtkActor> actor_;
    vtkSmartPointer<vtkRenderer> axesRenderer_;
    vtkSmartPointer<vtkAxesActor> axes_;

    std::vector<float> depthScratch_;
    std::size_t pointCount_ = 0;
    DepthRange colorRange_;
    double lastUpdateMs_ = 0;
    QColor background_{28, 28, 34};

    bool hadCloud_ = false;
    bool resetPending_ = false;
    // What the camera reset frames: tan of the half angles (x / z, y / z) and the median Z.
    double tanHalfX_ = 0.6, tanHalfY_ = 0.45, medianZ_ = 2.0;
    int cloudRows_ = 0;      ///< height of the last organized cloud (its angular resolution)
    float basePointSize_ = 2.f;
};

} // namespace tofmpi::gui
