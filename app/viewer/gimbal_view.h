// The gimbal of the paper's Figure 2 driven by the Euler view's angles:
// three nested rings, each turning about its own pivot, and an arrow on
// the inner ring. When the inner ring's pivot lines up with the outer
// ring's (the middle angle at its singular value) two rings turn about
// the same axis, one degree of freedom is lost, and the rings are drawn
// in the warning colour with a "gimbal lock" label.
#pragma once

#include "scene_model.h"

#include <vtkSmartPointer.h>

#include <QWidget>

#include <array>

class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkGenericOpenGLRenderWindow;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace quatviewer {

// The Euler triple the EulerLerp scheme in `conv` shows at time t: the
// linear interpolation of lqapp::euler_keys (t clamped to the track).
std::array<double, 3> lerped_euler(const lqapp::Track& track, lq_euler conv, double t);

// The orientation of each gimbal part (0 outer, 1 middle, 2 inner ring,
// 3 arrow) for the triple `angles` in `conv`, and whether the pivots of
// the inner and outer rings are within `lock_tol_rad` of parallel.
struct GimbalPose {
    std::array<lq_quatd, 4> part{};
    double pivot_angle_rad = 0;  // angle between outer and inner pivots (0 = locked)
    bool locked = false;
};
GimbalPose gimbal_pose(const std::array<double, 3>& angles, lq_euler conv, double lock_tol_rad);

class GimbalView : public QWidget {
    Q_OBJECT
public:
    explicit GimbalView(QWidget* parent = nullptr);
    ~GimbalView() override;

    // Drives the rings with `angles` in `conv`.
    void show_angles(const std::array<double, 3>& angles, lq_euler conv);

private:
    QVTKOpenGLNativeWidget* widget_;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkRenderer> renderer_;
    std::array<lqapp::Mesh, 4> meshes_;
    std::array<vtkSmartPointer<vtkPolyData>, 4> polys_;
    std::array<vtkSmartPointer<vtkActor>, 4> actors_;
    vtkSmartPointer<vtkTextActor> label_;
};

}  // namespace quatviewer
