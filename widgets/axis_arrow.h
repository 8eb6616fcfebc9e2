#pragma once
/// @file axis_arrow.h
/// The VTK prop of the floor's axis in the 3D view (see AxisArrow in cloud_view.h).

#include "cloud_view.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkRenderer;

namespace tofmpi::gui {

/// An AxisArrow drawn as a yellow unlit arrow, added to `renderer` and hidden until set.
class AxisArrowProp {
public:
    explicit AxisArrowProp(vtkRenderer* renderer);
    /// Places the arrow; an invalid one stays hidden whatever setVisible() says.
    void set(const AxisArrow& arrow);
    void setVisible(bool visible);
    bool visible() const;
    const AxisArrow& arrow() const { return arrow_; }

private:
    vtkSmartPointer<vtkActor> actor_;
    AxisArrow arrow_;
};

} // namespace tofmpi::gui
