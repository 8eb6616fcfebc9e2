#include "cloud_view.h"

#include <QElapsedTimer>

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace tofmpi::gui {

namespace {
/// Value at `percent` of a list (reordered in place); `fallback` when empty.
float percentile(std::vector<float>& v, double percent, float fallback)
{
    if (v.empty())
        return fallback;
    const auto k = std::min(v.size() - 1, std::size_t(percent / 100.0 * double(v.size() - 1)));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}
} // namespace

CloudView::CloudView(QWidget* parent) : VtkViewWidget(parent)
{
    xyz_ = vtkSmartPointer<vtkFloatArray>::New();
    xyz_->SetNumberOfComponents(3);
    points_ = vtkSmartPointer<vtkPoints>::New();
    points_->SetData(xyz_);

    colors_ = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors_->SetNumberOfComponents(4); // RGBA: used by the mapper as is, without a copy
    colors_->SetName("depth_colors");

    offsets_ = vtkSmartPointer<vtkTypeInt64Array>::New();
    connectivity_ = vtkSmartPointer<vtkTypeInt64Array>::New();
    offsets_->SetNumberOfTuples(1);
    offsets_->SetValue(0, 0);
    verts_ = vtkSmartPointer<vtkCellArray>::New();
    verts_->SetData(offsets_, connectivity_);

    polyData_ = vtkSmartPointer<vtkPolyData>::New();
    polyData_->SetPoints(points_);
    polyData_->SetVerts(verts_);
    polyData_->GetPointData()->SetScalars(colors_);

    mapper_ = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper_->SetInputData(polyData_);
    mapper_->ScalarVisibilityOn();
    mapper_->SetScalarModeToUsePointData();
    mapper_->SetColorModeToDirectScalars();

    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(mapper_);
    actor_->GetProperty()->SetPointSize(2.f);
    actor_->GetProperty()->LightingOff(); // the colours are the depth map, unshaded
    renderer()->AddActor(actor_);
    setBackground(background_);

    // Orientation hint: camera axes (X red, Y green, Z blue) in the lower-left corner.
    axes_ = vtkSmartPointer<vtkAxesActor>::New();
    axes_->SetTotalLength(1.0, 1.0, 1.0);
    axes_->SetShaftTypeToLine();
    axesRenderer_ = vtkSmartPointer<vtkRenderer>::New();
    axesRenderer_->SetViewport(0.0, 0.0, 0.16, 0.22);
    axesRenderer_->SetLayer(1);
    axesRenderer_->InteractiveOff();
    axesRenderer_->AddViewProp(axes_);
    renderWindow()->SetNumberOfLayers(2);
    renderWindow()->AddRenderer(axesRenderer_);

    resetPending_ = true;
}

// The renderers hold the props until VtkViewWidget's destructor releases the graphics
// resources with its context current and drops the render window.
CloudView::~CloudView() = default;

void CloudView::setCloud(const tofmpi::PointCloud& cloud, tofmpi::DepthKind colourBy,
                         const DepthRange& range)
{
    QElapsedTimer timer;
    timer.start();

    std::size_t n = 0;
    for (const auto& p : cloud.points)
        if (tofmpi::PointCloud::isValid(p))
            ++n;

    // Resizing within the current capacity keeps the allocations (in-place update).
    const auto count = vtkIdType(n);
    xyz_->SetNumberOfTuples(count);
    colors_->SetNumberOfTuples(count);
    connectivity_->SetNumberOfTuples(count);
    offsets_->SetNumberOfTuples(count + 1);
    depthScratch_.resize(n);

    float* xyz = n ? xyz_->GetPointer(0) : nullptr;
    auto* conn = n ? connectivity_->GetPointer(0) : nullptr;
    auto* off = offsets_->GetPointer(0);
    const int sampleStep = int(std::max<std::size_t>(1, n / 50000));
    std::vector<float> ax, ay, az;
    ax.reserve(n / std::size_t(sampleStep) + 1);
    ay.reserve(ax.capacity());
    az.reserve(ax.capacity());

    std::size_t i = 0;
    for (const auto& p : cloud.points) {
        if (!tofmpi::PointCloud::isValid(p))
            continue;
        xyz[3 * i] = p.x();
        xyz[3 * i + 1] = p.y();
        xyz[3 * i + 2] = p.z();
        depthScratch_[i] = tofmpi::pointDepthMm(p, colourBy);
        conn[i] = vtkTypeInt64(i);
        off[i] = vtkTypeInt64(i);
        if (int(i % std::size_t(sampleStep)) == 0) {
            ax.push_back(std::abs(p.x() / p.z()));
            ay.push_back(std::abs(p.y() / p.z()));
            az.push_back(p.z());
        }
        ++i;
    }
    off[n] = vtkTypeInt64(n);

    if (range.valid()) {
        colorRange_ = range;
    } else {
        std::vector<float> sample;
        sample.reserve(az.size());
        for (std::size_t k = 0; k < n; k += std::size_t(sampleStep))
            sample.push_back(depthScratch_[k]);
        colorRange_ = robustRange(sample);
    }
    unsigned char* rgb = n ? colors_->GetPointer(0) : nullptr;
    for (std::size_t k = 0; k < n; ++k) {
        const QRgb c = depthColor(depthScratch_[k], colorRange_);
        rgb[4 * k] = static_cast<unsigned char>(qRed(c));
        rgb[4 * k + 1] = static_cast<unsigned char>(qGreen(c));
        rgb[4 * k + 2] = static_cast<unsigned char>(qBlue(c));
        rgb[4 * k + 3] = 255;
    }

    if (n) {
        tanHalfX_ = percentile(ax, 99.5, 0.6f);
        tanHalfY_ = percentile(ay, 99.5, 0.45f);
        medianZ_ = percentile(az, 50.0, 2.0f);
    }
    pointCount_ = n;
    cloudRows_ = cloud.height;

    verts_->SetData(offsets_, connectivity_);
    xyz_->Modified();
    points_->Modified();
    colors_->Modified();
    verts_->Modified();
    polyData_->Modified();

    if (!hadCloud_ && n) {
        hadCloud_ = true;
        resetPending_ = true;
    }
    lastUpdateMs_ = timer.nsecsElapsed() * 1e-6;
    update();
}

void CloudView::clear()
{
    setCloud(tofmpi::PointCloud{});
    hadCloud_ = false;
}

void CloudView::setPointSize(float pixels)
{
    basePointSize_ = std::max(1.f, pixels);
    update();
}

float CloudView::renderedPointSize() const { return actor_->GetProperty()->GetPointSize(); }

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
        size = std::max(size, float(std::min(8.0, std::ceil(magnification * 1.05))));
    }
    if (size != actor_->GetProperty()->GetPointSize())
        actor_->GetProperty()->SetPointSize(size);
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
    resetPending_ = true;
    update();
}

void CloudView::applyCameraReset()
{
    resetPending_ = false;
    vtkCamera* camera = renderer()->GetActiveCamera();
    // OpenCV camera frame: +X right, +Y down, +Z forward. Look along +Z with -Y up.
    camera->SetPosition(0.0, 0.0, 0.0);
    camera->SetFocalPoint(0.0, 0.0, std::max(0.1, medianZ_));
    camera->SetViewUp(0.0, -1.0, 0.0);
    // Vertical view angle that shows the whole cloud in the widget's aspect ratio.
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
    if (resetPending_ && pointCount_ > 0)
        applyCameraReset();
    else if (pointCount_ > 0)
        renderer()->ResetCameraClippingRange();
    syncAxesCamera();
    updatePointSize();
    VtkViewWidget::paintGL();
}

} // namespace tofmpi::gui
