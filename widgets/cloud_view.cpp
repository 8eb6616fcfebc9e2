#include "cloud_view.h"

#include "axis_arrow.h"

#include <QElapsedTimer>
#include <QMouseEvent>

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tofmpi::gui {

namespace {
/// Below this magnification (screen pixels per point spacing) the view draws every other point.
constexpr double kLodMagnification = 0.55;
/// A full-detail render slower than this (ms) makes the view thin out earlier.
constexpr double kSlowMs = 30.0;
} // namespace

// ---- one cloud in the scene --------------------------------------------------------------

struct CloudView::Layer {
    vtkSmartPointer<vtkFloatArray> xyz = vtkSmartPointer<vtkFloatArray>::New();
    vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
    vtkSmartPointer<vtkUnsignedCharArray> colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    vtkSmartPointer<vtkTypeInt64Array> offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
    vtkSmartPointer<vtkTypeInt64Array> connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
    vtkSmartPointer<vtkCellArray> verts = vtkSmartPointer<vtkCellArray>::New();
    vtkSmartPointer<vtkPolyData> polyData = vtkSmartPointer<vtkPolyData>::New();
    vtkSmartPointer<vtkPolyDataMapper> mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    vtkSmartPointer<vtkActor> actor = vtkSmartPointer<vtkActor>::New();
    std::vector<std::int32_t> pixelOf; ///< vertex -> pixel index of the organized cloud
    std::vector<float> depthMm;        ///< vertex -> depth for colouring
    std::size_t count = 0;

    explicit Layer(vtkRenderer* renderer)
    {
        xyz->SetNumberOfComponents(3);
        points->SetData(xyz);
        colors->SetNumberOfComponents(4); // RGBA: used by the mapper as is, without a copy
        offsets->SetNumberOfTuples(1);
        offsets->SetValue(0, 0);
        verts->SetData(offsets, connectivity);
        polyData->SetPoints(points);
        polyData->SetVerts(verts);
        polyData->GetPointData()->SetScalars(colors);
        mapper->SetInputData(polyData);
        mapper->ScalarVisibilityOn();
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDirectScalars();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetPointSize(2.f);
        actor->GetProperty()->LightingOff(); // the colours are the depth map, unshaded
        renderer->AddActor(actor);
    }
    void resize(std::size_t n)
    {
        // Resizing within the current capacity keeps the allocations (in-place update).
        const auto c = vtkIdType(n);
        xyz->SetNumberOfTuples(c);
        colors->SetNumberOfTuples(c);
        pixelOf.resize(n);
        depthMm.resize(n);
        count = n;
    }
    /// One vertex cell per point.
    void buildCells()
    {
        connectivity->SetNumberOfTuples(vtkIdType(count));
        offsets->SetNumberOfTuples(vtkIdType(count) + 1);
        auto* conn = count ? connectivity->GetPointer(0) : nullptr;
        auto* off = offsets->GetPointer(0);
        for (std::size_t k = 0; k < count; ++k) {
            conn[k] = vtkTypeInt64(k);
            off[k] = vtkTypeInt64(k);
        }
        off[count] = vtkTypeInt64(count);
        cells = count;
    }
    std::size_t cells = 0; ///< vertices drawn

    void modified()
    {
        verts->SetData(offsets, connectivity);
        xyz->Modified();
        points->Modified();
        colors->Modified();
        verts->Modified();
        polyData->Modified();
    }
};

CloudView::CloudView(QWidget* parent) : VtkViewWidget(parent)
{
    raw_ = std::make_unique<Layer>(renderer());
    gt_ = std::make_unique<Layer>(renderer());
    renderer()->UseDepthPeelingOff(); // two translucent quads: plain alpha blending
    setBackground(background_);

    // The loose and the tight patch, then the outlines of their inlier bands (+-threshold).
    for (int i = 0; i < 2 + 2 * kPatches; ++i) {
        auto source = vtkSmartPointer<vtkPlaneSource>::New();
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputConnection(source->GetOutputPort());
        auto actor = vtkSmartPointer<vtkActor>::New();
        actor->SetMapper(mapper);
        actor->GetProperty()->LightingOff();
        if (i < kPatches) {
            actor->GetProperty()->SetOpacity(0.28);
            actor->GetProperty()->EdgeVisibilityOn();
            actor->GetProperty()->SetLineWidth(2.f);
        } else {
            actor->GetProperty()->SetRepresentationToWireframe();
            actor->GetProperty()->SetOpacity(0.8);
            actor->GetProperty()->SetLineWidth(1.f);
        }
        actor->VisibilityOff();
        renderer()->AddActor(actor);
        planeSources_.push_back(source);
        planeActors_.push_back(actor);
        planeValid_.push_back(false);
    }

    axisArrow_ = std::make_unique<AxisArrowProp>(renderer());

    markerData_ = vtkSmartPointer<vtkPolyData>::New();
    auto markerPoints = vtkSmartPointer<vtkPoints>::New();
    markerPoints->SetNumberOfPoints(1);
    markerPoints->SetPoint(0, 0, 0, 1);
    auto markerVerts = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType id = 0;
    markerVerts->InsertNextCell(1, &id);
    markerData_->SetPoints(markerPoints);
    markerData_->SetVerts(markerVerts);
    auto markerMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    markerMapper->SetInputData(markerData_);
    markerActor_ = vtkSmartPointer<vtkActor>::New();
    markerActor_->SetMapper(markerMapper);
    markerActor_->GetProperty()->SetColor(1.0, 0.0, 1.0);
    markerActor_->GetProperty()->SetPointSize(14.f);
    markerActor_->GetProperty()->RenderPointsAsSpheresOn();
    markerActor_->VisibilityOff();
    renderer()->AddActor(markerActor_);

    // Orientation hint: camera axes (X red, Y green, Z blue) in the lower-left corner.
    axes_ = vtkSmartPointer<vtkAxesActor>::New();
    axes_->SetTotalLength(1.0, 1.0, 1.0);
    axes_->SetShaftTypeToLine();
    axes_->AxisLabelsOff(); // text labels cost ~10 ms a frame on software OpenGL
    axesRenderer_ = vtkSmartPointer<vtkRenderer>::New();
    axesRenderer_->SetViewport(0.0, 0.0, 0.16, 0.22);
    axesRenderer_->SetLayer(1);
    axesRenderer_->InteractiveOff();
    axesRenderer_->AddViewProp(axes_);
    renderWindow()->SetNumberOfLayers(2);
    renderWindow()->AddRenderer(axesRenderer_);

    resetPending_ = true;
    updateVisibility();
}

// The renderers hold the props until VtkViewWidget's destructor releases the graphics
// resources with its context current and drops the render window.
CloudView::~CloudView() = default;

std::size_t CloudView::pointCount() const { return rawValid_; }

std::size_t CloudView::drawnPointCount() const
{
    std::size_t n = raw_->actor->GetVisibility() ? raw_->cells : 0;
    return n + (gt_->actor->GetVisibility() ? gt_->cells : 0);
}

std::size_t CloudView::groundTruthPointCount() const
{
    return show_ == Show::Raw ? 0 : gt_->count;
}

bool CloudView::hasGroundTruth() const { return !gtCloud_.points.empty(); }

AxisArrow CloudView::visibleFloorAxis() const
{
    return axisArrow_->visible() ? axisArrow_->arrow() : AxisArrow{};
}

int CloudView::visiblePlaneCount() const
{
    int n = 0;
    for (std::size_t i = 0; i < std::size_t(kPatches); ++i)
        n += planeActors_[i]->GetVisibility() ? 1 : 0;
    return n;
}

int CloudView::visibleBandCount() const
{
    int n = 0;
    for (std::size_t i = kPatches; i < planeActors_.size(); ++i)
        n += planeActors_[i]->GetVisibility() ? 1 : 0;
    return n / 2;
}

void CloudView::fillLayer(Layer& layer, const tofmpi::PointCloud& cloud, bool floorOnly)
{
    // Only the points drawn at the current level of detail go to VTK: it packs every point of
    // its input into the vertex buffer, drawn or not.
    const bool useLabels = floorOnly && !labels_.empty() &&
                           labels_.total() == cloud.points.size();
    const std::size_t total = cloud.points.size();
    const std::size_t width = std::size_t(std::max(1, cloud.width));
    const std::size_t rows = (total + width - 1) / width;
    const std::size_t lod = std::size_t(std::max(1, lod_));
    // Rows and columns stepped by the level of detail (no division per point).
    auto forEachDrawn = [&](auto&& visit) {
        for (std::size_t v = 0; v < rows; v += lod) {
            const std::size_t rowStart = v * width, rowEnd = std::min(total, rowStart + width);
            for (std::size_t i = rowStart; i < rowEnd; i += lod)
                if (tofmpi::PointCloud::isValid(cloud.points[i]) &&
                    (!floorOnly || (useLabels && labels_.data[i] >= kClassFloor)))
                    visit(i);
        }
    };
    std::size_t n = 0;
    forEachDrawn([&](std::size_t) { ++n; });
    layer.resize(n);
    float* xyz = n ? layer.xyz->GetPointer(0) : nullptr;
    std::size_t k = 0;
    forEachDrawn([&](std::size_t i) {
        const auto& p = cloud.points[i];
        xyz[3 * k] = p.x();
        xyz[3 * k + 1] = p.y();
        xyz[3 * k + 2] = p.z();
        layer.depthMm[k] = tofmpi::pointDepthMm(p, depthKind_);
        layer.pixelOf[k] = std::int32_t(i);
        ++k;
    });
    layer.buildCells();
}

void CloudView::colorLayer(Layer& layer, bool groundTruth)
{
    unsigned char* rgba = layer.count ? layer.colors->GetPointer(0) : nullptr;
    const bool byClass = colorBy_ == ColorBy::Class && !labels_.empty();
    const bool byMultipath = colorBy_ == ColorBy::Multipath && !multipath_.empty();
    const bool byCorrection = colorBy_ == ColorBy::Correction && !correction_.empty();
    const bool floorTint = groundTruth && show_ == Show::Both && !byClass && !byMultipath && !byCorrection;
    for (std::size_t k = 0; k < layer.count; ++k) {
        QRgb c;
        const std::size_t px = std::size_t(layer.pixelOf[k]);
        const float bias = byMultipath && px < multipath_.total() ? multipath_.at<float>(int(px)) : 0.f;
        const PointClass cls = byClass && std::size_t(layer.pixelOf[k]) < labels_.total()
                                   ? PointClass(labels_.data[layer.pixelOf[k]])
                                   : kClassOther;
        const float moved = byCorrection && px < correction_.total() ? correction_.at<float>(int(px)) : 0.f;
        if (byCorrection && moved != 0.f) {
            // Diverging: blue towards the camera (GT nearer than raw), red away, white none.
            c = mapColor(ColorMap::Diverging, 0.5f + 0.5f * std::clamp(moved / correctionTop_, -1.f, 1.f));
        } else if (byCorrection) {
            c = depthColor(layer.depthMm[k], colorRange_, ColorMap::Grey);
            c = qRgb(40 + qRed(c) / 2, 40 + qGreen(c) / 2, 40 + qBlue(c) / 2);
        } else if (byMultipath) {
            // Turbo from no multipath to the frame's 99th percentile; grey: not modelled.
            c = bias > 0 ? mapColor(ColorMap::Turbo, std::min(1.f, bias / multipathTop_)) : qRgb(90, 90, 90);
        } else if (floorTint) {
            c = qRgb(235, 235, 245); // the rectified floor over the raw cloud
        } else if (byClass && cls != kClassOther) {
            c = pointClassColor(cls);
        } else if (byClass) {
            c = depthColor(layer.depthMm[k], colorRange_, ColorMap::Grey);
            c = qRgb(40 + qRed(c) / 2, 40 + qGreen(c) / 2, 40 + qBlue(c) / 2);
        } else {
            c = depthColor(layer.depthMm[k], colorRange_, map_);
        }
        rgba[4 * k] = static_cast<unsigned char>(qRed(c));
        rgba[4 * k + 1] = static_cast<unsigned char>(qGreen(c));
        rgba[4 * k + 2] = static_cast<unsigned char>(qBlue(c));
        rgba[4 * k + 3] = 255;
    }
    layer.modified();
}

void CloudView::setCloud(const tofmpi::PointCloud& cloud, tofmpi::DepthKind colourBy,
                         const DepthRange& range)
{
    QElapsedTimer timer;
    timer.start();
    depthKind_ = colourBy;
    gtCloud_ = {};
    labels_ = cv::Mat();
    multipath_ = cv::Mat();
    correction_ = cv::Mat();
    rawCloud_ = cloud;
    rawValid_ = 0;
    for (const auto& p : cloud.points)
        rawValid_ += tofmpi::PointCloud::isValid(p) ? 1 : 0;
    fillLayer(*raw_, rawCloud_, false);
    gt_->resize(0);
    gt_->buildCells();
    gt_->modified();

    // What the camera reset frames, from a subsample of the points.
    const std::size_t n = raw_->count;
    const std::size_t step = std::max<std::size_t>(1, n / 50000);
    std::vector<float> ax, ay, az, sy, sample;
    const float* xyz = n ? raw_->xyz->GetPointer(0) : nullptr;
    for (std::size_t k = 0; k < n; k += step) {
        const float x = xyz[3 * k], y = xyz[3 * k + 1], z = xyz[3 * k + 2];
        ax.push_back(std::abs(x / z));
        ay.push_back(std::abs(y / z));
        sy.push_back(y / z);
        az.push_back(z);
        sample.push_back(raw_->depthMm[k]);
    }
    colorRange_ = range.valid() ? range : robustRange(sample);
    if (n) {
        tanHalfX_ = samplePercentile(ax, 99.5, 0.6f);
        tanHalfY_ = samplePercentile(ay, 99.5, 0.45f);
        medianZ_ = samplePercentile(az, 50.0, 2.0f);
        lowerTan_ = samplePercentile(sy, 75.0, 0.2f);
    }
    cloudRows_ = cloud.height;
    cloudColumns_ = cloud.width;
    colorLayer(*raw_, false);
    for (std::size_t i = 0; i < planeActors_.size(); ++i) {
        planeActors_[i]->VisibilityOff();
        planeValid_[i] = false;
    }
    axisArrow_->set({});
    updateVisibility();
    updateMarker();

    if (!hadCloud_ && n) {
        hadCloud_ = true;
        resetPending_ = !follower_;
    }
    lastUpdateMs_ = timer.nsecsElapsed() * 1e-6;
    update();
}

void CloudView::setGroundTruth(const tofmpi::PointCloud& cloud, const cv::Mat& labels,
                               const std::vector<PlanePatch>& planes, const AxisArrow& axis)
{
    QElapsedTimer timer;
    timer.start();
    gtCloud_ = cloud;
    labels_ = labels.total() == cloud.points.size() ? labels : cv::Mat();
    fillLayer(*gt_, gtCloud_, show_ == Show::Both);
    colorLayer(*gt_, true);
    if (colorBy_ == ColorBy::Class)
        colorLayer(*raw_, false);
    for (std::size_t i = 0; i < planeActors_.size(); ++i) {
        // Patch i, or for i >= kPatches the band outline of patch (i - kPatches) / 2 on its
        // near (even) or far (odd) side.
        const std::size_t j = i < std::size_t(kPatches) ? i : (i - kPatches) / 2;
        const bool band = i >= std::size_t(kPatches);
        const bool ok = j < planes.size() && planes[j].valid && (!band || planes[j].bandM > 0);
        planeValid_[i] = ok;
        planeActors_[i]->SetVisibility(ok && planesVisible_);
        if (!ok)
            continue;
        const PlanePatch& p = planes[j];
        Eigen::Vector3f shift = Eigen::Vector3f::Zero();
        if (band)
            shift = (p.point1 - p.origin).cross(p.point2 - p.origin).normalized() * p.bandM *
                    ((i - kPatches) % 2 ? 1.f : -1.f);
        const Eigen::Vector3f o = p.origin + shift, a = p.point1 + shift, b = p.point2 + shift;
        planeSources_[i]->SetOrigin(o.x(), o.y(), o.z());
        planeSources_[i]->SetPoint1(a.x(), a.y(), a.z());
        planeSources_[i]->SetPoint2(b.x(), b.y(), b.z());
        planeActors_[i]->GetProperty()->SetColor(p.color.redF(), p.color.greenF(), p.color.blueF());
        planeActors_[i]->GetProperty()->SetEdgeColor(p.color.redF(), p.color.greenF(), p.color.blueF());
    }
    axisArrow_->set(axis);
    updateVisibility();
    updateMarker();
    lastUpdateMs_ = timer.nsecsElapsed() * 1e-6;
    if (groundTruthVisible())
        update();
}

bool CloudView::groundTruthVisible() const
{
    return show_ != Show::Raw || colorBy_ == ColorBy::Class;
}

void CloudView::clearGroundTruth()
{
    gtCloud_ = {};
    labels_ = cv::Mat();
    gt_->resize(0);
    gt_->buildCells();
    gt_->modified();
    for (std::size_t i = 0; i < planeActors_.size(); ++i) {
        planeActors_[i]->VisibilityOff();
        planeValid_[i] = false;
    }
    axisArrow_->set({});
    correction_ = cv::Mat();
    if (colorBy_ == ColorBy::Class || colorBy_ == ColorBy::Correction)
        colorLayer(*raw_, false);
    updateVisibility();
    update();
}

void CloudView::clear()
{
    setCloud(tofmpi::PointCloud{});
    marker_ = {-1, -1};
    updateMarker();
    hadCloud_ = false;
}

void CloudView::recolorLayers()
{
    colorLayer(*raw_, false);
    if (hasGroundTruth()) {
        fillLayer(*gt_, gtCloud_, show_ == Show::Both);
        colorLayer(*gt_, true);
    }
    updateVisibility();
    updateMarker();
    update();
}

void CloudView::setShowMode(Show show)
{
    if (show == show_)
        return;
    show_ = show;
    recolorLayers();
}

void CloudView::setMultipath(const cv::Mat& biasMm)
{
    multipath_ = biasMm.type() == CV_32FC1 ? biasMm : cv::Mat();
    multipathTop_ = std::max(1.f, positiveQuantile(multipath_, 0.99, 1.f));
    if (colorBy_ == ColorBy::Multipath)
        recolorLayers();
}

void CloudView::setCorrection(const cv::Mat& correctionMm)
{
    correction_ = correctionMm.type() == CV_32FC1 ? correctionMm : cv::Mat();
    correctionTop_ = std::max(1.f, positiveQuantile(cv::Mat(cv::abs(correction_)), 0.99, 1.f));
    if (colorBy_ == ColorBy::Correction)
        recolorLayers();
}

void CloudView::setColorBy(ColorBy by)
{
    if (by == colorBy_)
        return;
    colorBy_ = by;
    recolorLayers();
}

void CloudView::setColorMap(ColorMap map)
{
    if (map == map_)
        return;
    map_ = map;
    recolorLayers();
}

void CloudView::setPlanesVisible(bool visible)
{
    planesVisible_ = visible;
    if (!hasGroundTruth())
        return;
    for (std::size_t i = 0; i < planeActors_.size(); ++i)
        planeActors_[i]->SetVisibility(planeValid_[i] && visible && show_ != Show::Raw);
    axisArrow_->setVisible(visible && show_ != Show::Raw);
    update();
}

void CloudView::updateVisibility()
{
    const bool gt = hasGroundTruth();
    raw_->actor->SetVisibility(show_ == Show::Raw || show_ == Show::Both || !gt);
    gt_->actor->SetVisibility(gt && show_ != Show::Raw);
    for (std::size_t i = 0; i < planeActors_.size(); ++i)
        planeActors_[i]->SetVisibility(gt && planeValid_[i] && planesVisible_ && show_ != Show::Raw);
    axisArrow_->setVisible(gt && planesVisible_ && show_ != Show::Raw);
}

void CloudView::setMarker(const QPoint& pixel)
{
    marker_ = pixel;
    updateMarker();
    update();
}

void CloudView::updateMarker()
{
    // From the full clouds (the drawn points may be thinned out): the ground-truth point when
    // the ground truth is shown, else the raw one.
    const bool gtShown = show_ != Show::Raw && hasGroundTruth();
    const tofmpi::PointCloud& cloud = gtShown ? gtCloud_ : rawCloud_;
    const Eigen::Vector3f* p = nullptr;
    if (marker_.x() >= 0 && marker_.y() >= 0 && marker_.x() < cloud.width && marker_.y() < cloud.height) {
        const std::size_t pixel = std::size_t(marker_.y()) * std::size_t(cloud.width) + std::size_t(marker_.x());
        if (pixel < cloud.points.size() && tofmpi::PointCloud::isValid(cloud.points[pixel]))
            p = &cloud.points[pixel];
    }
    if (!p) {
        markerActor_->VisibilityOff();
        return;
    }
    // Slightly towards the sensor so the mark is not hidden by its own point.
    markerData_->GetPoints()->SetPoint(0, p->x() * 0.985, p->y() * 0.985, p->z() * 0.985);
    markerData_->GetPoints()->Modified();
    markerData_->Modified();
    markerActor_->VisibilityOn();
}

QPoint CloudView::pickPixel(const QPointF& widgetPos)
{
    if (cloudRows_ <= 0 || cloudColumns_ <= 0)
        return {-1, -1};
    vtkRenderer* ren = renderer();
    const qreal dpr = devicePixelRatioF();
    const double x = widgetPos.x() * dpr, y = (height() - widgetPos.y()) * dpr;
    double w0[4], w1[4];
    ren->SetDisplayPoint(x, y, 0.0);
    ren->DisplayToWorld();
    ren->GetWorldPoint(w0);
    ren->SetDisplayPoint(x, y, 1.0);
    ren->DisplayToWorld();
    ren->GetWorldPoint(w1);
    if (w0[3] == 0 || w1[3] == 0)
        return {-1, -1};
    const Eigen::Vector3f a(float(w0[0] / w0[3]), float(w0[1] / w0[3]), float(w0[2] / w0[3]));
    const Eigen::Vector3f b(float(w1[0] / w1[3]), float(w1[1] / w1[3]), float(w1[2] / w1[3]));
    const Eigen::Vector3f dir = (b - a).normalized();
    // Tolerance: the angle of 5 screen pixels. Among the points within it, the nearest surface.
    vtkCamera* camera = ren->GetActiveCamera();
    const double pixelAngle = 2.0 * std::tan(camera->GetViewAngle() * M_PI / 360.0) / std::max(1, height());
    const float tol2 = float(std::pow(5.0 * pixelAngle, 2));
    float best = tol2, bestT = 0;
    std::int32_t bestPixel = -1;
    for (const Layer* layer : {raw_.get(), gt_.get()}) { // every visible layer
        if (!layer->actor->GetVisibility() || !layer->count)
            continue;
        const float* xyz = layer->xyz->GetPointer(0);
        for (std::size_t k = 0; k < layer->count; ++k) {
            const Eigen::Vector3f v = Eigen::Vector3f(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]) - a;
            const float t = v.dot(dir);
            if (t <= 0)
                continue;
            const float ratio = (v.squaredNorm() - t * t) / (t * t);
            if (ratio < tol2 && (bestPixel < 0 || t < bestT * 0.98f || (t < bestT * 1.02f && ratio < best))) {
                best = ratio;
                bestT = t;
                bestPixel = layer->pixelOf[k];
            }
        }
    }
    if (bestPixel < 0)
        return {-1, -1};
    return QPoint(bestPixel % cloudColumns_, bestPixel / cloudColumns_);
}

void CloudView::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
        pressPos_ = event->position();
    VtkViewWidget::mousePressEvent(event);
}

void CloudView::mouseReleaseEvent(QMouseEvent* event)
{
    VtkViewWidget::mouseReleaseEvent(event);
    if (event->button() == Qt::LeftButton && pressPos_.x() >= 0 &&
        (event->position() - pressPos_).manhattanLength() <= 3) {
        const QPoint p = pickPixel(event->position());
        if (p.x() >= 0) {
            setMarker(p);
            Q_EMIT pointPicked(p.x(), p.y());
        }
    }
    pressPos_ = {-1, -1};
}

void CloudView::setAdaptiveDetail(bool on)
{
    adaptiveDetail_ = on;
    update();
}

void CloudView::setPointSize(float pixels)
{
    basePointSize_ = std::max(1.f, pixels);
    update();
}

float CloudView::renderedPointSize() const { return raw_->actor->GetProperty()->GetPointSize(); }

void CloudView::updatePointSize()
{
    float size = basePointSize_;
    vtkCamera* camera = renderer()->GetActiveCamera();
    const int* px = renderWindow()->GetSize();
    if (cloudRows_ > 0 && px[1] > 0 && camera->GetDistance() > 1e-6) {
        // Spacing of neighbouring points at the median depth (m) over the size of a screen
        // pixel at the focal point (m): the magnification of the cloud on screen.
        const double spacing = medianZ_ * 2.0 * tanHalfY_ / cloudRows_;
        const double pixel = 2.0 * camera->GetDistance() *
                             std::tan(camera->GetViewAngle() * M_PI / 360.0) / px[1];
        const double magnification = spacing / pixel;
        // Level of detail: with two or more points per screen pixel each way, every N-th row
        // and column is drawn, N the smallest that spaces the drawn points kLodMagnification
        // pixels or more (the same picture; llvmpipe's render time is proportional to the
        // points drawn). On a slow renderer (software OpenGL: drawing every point would take
        // over kSlowMs) they are spaced about a pixel and a half (points of two pixels or more
        // still close the surfaces): it thins out at about one point per pixel already.
        const std::size_t all = rawValid_ + (gt_->actor->GetVisibility() ? rawValid_ : 0);
        const bool slow = msPerPoint_ * double(all) > kSlowMs;
        const double spacingWanted = slow ? 1.5 : kLodMagnification;
        const int lod = adaptiveDetail_ && magnification > 0
                            ? std::clamp(int(std::ceil(spacingWanted / magnification - 1e-9)), 1, 4)
                            : 1;
        if (lod != lod_) {
            lod_ = lod;
            fillLayer(*raw_, rawCloud_, false);
            colorLayer(*raw_, false);
            if (hasGroundTruth()) {
                fillLayer(*gt_, gtCloud_, show_ == Show::Both);
                colorLayer(*gt_, true);
            }
        }
        // Thinned out by 3 or more, points a pixel larger close the gaps where the surface is
        // nearer (magnified more) than its median depth.
        size = std::max(size, float(std::min(8.0, std::ceil(magnification * lod_ * 1.05) + (lod_ >= 3 ? 1 : 0))));
    }
    for (Layer* layer : {raw_.get(), gt_.get()})
        if (size != layer->actor->GetProperty()->GetPointSize())
            layer->actor->GetProperty()->SetPointSize(size);
}

void CloudView::setBackground(const QColor& color)
{
    background_ = color;
    renderer()->SetBackground(color.redF(), color.greenF(), color.blueF());
    update();
}

void CloudView::setAxesVisible(bool visible)
{
    axes_->SetVisibility(visible);
    update();
}

void CloudView::resetCamera()
{
    if (follower_)
        return; // the leader frames the shared camera
    resetPending_ = true;
    update();
}

void CloudView::shareCameraOf(CloudView* leader)
{
    renderer()->SetActiveCamera(leader->renderer()->GetActiveCamera());
    follower_ = true;
    resetPending_ = false;
    update();
}

std::array<double, 10> CloudView::cameraPose() const
{
    vtkCamera* c = renderer()->GetActiveCamera();
    std::array<double, 10> pose{};
    c->GetPosition(&pose[0]);
    c->GetFocalPoint(&pose[3]);
    c->GetViewUp(&pose[6]);
    pose[9] = c->GetViewAngle();
    return pose;
}

void CloudView::applyCameraReset()
{
    resetPending_ = false;
    vtkCamera* camera = renderer()->GetActiveCamera();
    // OpenCV camera frame: +X right, +Y down, +Z forward. Oblique: from above and behind the
    // sensor (-Y up), looking down at the lower middle of the cloud, where a floor is, so that
    // its bend shows without turning the view.
    const double z = std::max(0.1, medianZ_);
    const double elevation = kResetElevationDeg * M_PI / 180.0, distance = 1.6 * z;
    const double focal[3] = {0.0, z * std::clamp(lowerTan_, -1.0, 1.0), z};
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0], focal[1] - distance * std::sin(elevation),
                        focal[2] - distance * std::cos(elevation));
    camera->SetViewUp(0.0, -std::cos(elevation), std::sin(elevation));
    // Vertical view angle that shows the whole cloud in the widget's aspect ratio (as seen from
    // the sensor; from 1.6x further away it leaves a margin for the tilt).
    const double aspect = height() > 0 ? double(width()) / double(height()) : 4.0 / 3.0;
    const double tanHalf = std::max(tanHalfY_, tanHalfX_ / std::max(0.1, aspect)) * 1.06;
    const double angle = 2.0 * std::atan(tanHalf) * 180.0 / M_PI;
    camera->SetViewAngle(std::clamp(angle, 10.0, 150.0));
    renderer()->ResetCameraClippingRange();
}

void CloudView::syncAxesCamera()
{
    vtkCamera* main = renderer()->GetActiveCamera();
    vtkCamera* cam = axesRenderer_->GetActiveCamera();
    double dop[3];
    main->GetDirectionOfProjection(dop);
    const double distance = 4.5;
    cam->SetFocalPoint(0.0, 0.0, 0.0);
    cam->SetPosition(-dop[0] * distance, -dop[1] * distance, -dop[2] * distance);
    cam->SetViewUp(main->GetViewUp());
    cam->SetViewAngle(30.0);
    axesRenderer_->ResetCameraClippingRange();
}

void CloudView::paintGL()
{
    if (resetPending_ && rawValid_ > 0)
        applyCameraReset();
    else if (rawValid_ > 0)
        renderer()->ResetCameraClippingRange();
    syncAxesCamera();
    updatePointSize();
    VtkViewWidget::paintGL();
    const std::size_t drawn = drawnPointCount();
    if (drawn > 20000)
        msPerPoint_ = lastRenderMs() / double(drawn);
}

} // namespace tofmpi::gui
