#include "axis_arrow.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tofmpi::gui {

AxisArrow floorAxisArrow(const PlanePatch& floor, const Eigen::Vector3d& upAxis, const tofmpi::PointCloud& cloud,
                         const cv::Mat& floorMask)
{
    AxisArrow a;
    const double n = upAxis.norm();
    if (!floor.valid || !(n > 1e-9))
        return a;
    const Eigen::Vector3f e1 = floor.point1 - floor.origin, e2 = floor.point2 - floor.origin;
    const float side = std::min(e1.norm(), e2.norm());
    if (!(side > 0) || !std::isfinite(side))
        return a;
    if (floorMask.type() != CV_8UC1 || floorMask.total() != cloud.points.size())
        return a;
    const float length = std::clamp(side / 3.f, 0.1f, 1.0f);
    const Eigen::Vector3f centre = floor.origin + 0.5f * (e1 + e2);
    float best = std::numeric_limits<float>::infinity();
    const std::size_t step = std::max<std::size_t>(1, cloud.points.size() / 100000);
    for (std::size_t i = 0; i < cloud.points.size(); i += step) {
        const Eigen::Vector3f& p = cloud.points[i];
        if (!floorMask.data[i] || !tofmpi::PointCloud::isValid(p))
            continue;
        const float d2 = (p - centre).squaredNorm();
        if (d2 < best) {
            best = d2;
            a.base = p;
        }
    }
    if (!std::isfinite(best))
        return a;
    a.tip = a.base + length * (upAxis / n).cast<float>();
    a.valid = true;
    return a;
}

AxisArrowProp::AxisArrowProp(vtkRenderer* renderer)
{
    auto source = vtkSmartPointer<vtkArrowSource>::New(); // unit arrow along +X
    source->SetTipLength(0.25);
    source->SetTipRadius(0.07);
    source->SetShaftRadius(0.025);
    source->SetShaftResolution(12);
    source->SetTipResolution(16);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(source->GetOutputPort());
    actor_ = vtkSmartPointer<vtkActor>::New();
    actor_->SetMapper(mapper);
    actor_->GetProperty()->SetColor(1.0, 0.86, 0.1);
    actor_->GetProperty()->LightingOff();
    actor_->PickableOff();
    actor_->VisibilityOff();
    renderer->AddActor(actor_);
}

void AxisArrowProp::set(const AxisArrow& arrow)
{
    arrow_ = arrow;
    if (!arrow.valid) {
        actor_->VisibilityOff();
        return;
    }
    // The unit +X arrow scaled to the length and turned onto the axis, at the base.
    const Eigen::Vector3f d = arrow.tip - arrow.base;
    const float length = d.norm();
    const Eigen::Matrix3f turn = Eigen::Quaternionf::FromTwoVectors(Eigen::Vector3f::UnitX(), d / length).toRotationMatrix();
    auto m = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            m->SetElement(r, c, turn(r, c) * length);
        m->SetElement(r, 3, arrow.base[r]);
    }
    actor_->SetUserMatrix(m);
}

void AxisArrowProp::setVisible(bool visible) { actor_->SetVisibility(visible && arrow_.valid); }

bool AxisArrowProp::visible() const { return actor_->GetVisibility() != 0; }

} // namespace tofmpi::gui
