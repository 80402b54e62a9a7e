#include "gimbal_view.h"

#include "mesh_to_vtk.h"

#include "common/builtin_meshes.h"

#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>

namespace quatviewer {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr double kLockTolRad = 5.0 / kDeg;
constexpr double kColors[4][3] = {{0.85, 0.3, 0.3}, {0.3, 0.75, 0.35}, {0.3, 0.5, 0.9}, {0.95, 0.85, 0.3}};
constexpr double kLockColor[3] = {1.0, 0.45, 0.0};

lq_vec3d unit_axis(int a)
{
    return {a == 0 ? 1.0 : 0.0, a == 1 ? 1.0 : 0.0, a == 2 ? 1.0 : 0.0};
}

}  // namespace

std::array<double, 3> lerped_euler(const lqapp::Track& track, lq_euler conv, double t)
{
    const auto keys = lqapp::euler_keys(track, conv);
    if (keys.empty()) return {0, 0, 0};
    if (keys.size() == 1 || t <= track.keys.front().time) return keys.front();
    if (t >= track.keys.back().time) return keys.back();
    std::size_t k = 0;
    while (k + 2 < track.keys.size() && t >= track.keys[k + 1].time) ++k;
    const double u = (t - track.keys[k].time) / (track.keys[k + 1].time - track.keys[k].time);
    std::array<double, 3> e{};
    for (int i = 0; i < 3; ++i) e[i] = keys[k][i] + (keys[k + 1][i] - keys[k][i]) * u;
    return e;
}

GimbalPose gimbal_pose(const std::array<double, 3>& angles, lq_euler conv, double lock_tol_rad)
{
    GimbalPose pose;
    int axes[3] = {0, 1, 2};
    if (lq_euler_axes(conv, axes) != LQ_OK) return pose;
    // A physical gimbal nests its rotations intrinsically (each ring turns
    // in its parent's frame). Extrinsic "abc" with angles (p, q, r) is the
    // same rotation as intrinsic "CBA" with angles (r, q, p).
    int b[3] = {axes[0], axes[1], axes[2]};
    double e[3] = {angles[0], angles[1], angles[2]};
    if (!lq_euler_is_intrinsic(conv)) {
        std::swap(b[0], b[2]);
        std::swap(e[0], e[2]);
    }
    lq_quatd frame = lq_quatd_identity();
    for (int level = 0; level < 3; ++level) {
        frame = lq_quatd_mul(frame, lq_quatd_from_axis_angle(unit_axis(b[level]), e[level]));
        // Ring `level` is modelled turning about axis `level` (x, y, z);
        // turn the model so its pivot is the sequence's axis instead.
        const lq_quatd home = lq_quatd_from_two_vectors(unit_axis(level), unit_axis(b[level]));
        pose.part[static_cast<std::size_t>(level)] = lq_quatd_mul(frame, home);
        if (level == 1) {
            const lq_vec3d inner_pivot = lq_quatd_rotate(frame, unit_axis(b[2]));
            const lq_vec3d outer_pivot = unit_axis(b[0]);
            const double c = inner_pivot.x * outer_pivot.x + inner_pivot.y * outer_pivot.y + inner_pivot.z * outer_pivot.z;
            pose.pivot_angle_rad = std::acos(std::min(1.0, std::fabs(c)));
        }
    }
    pose.part[3] = frame;
    pose.locked = pose.pivot_angle_rad <= lock_tol_rad;
    return pose;
}

GimbalView::GimbalView(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    widget_ = new QVTKOpenGLNativeWidget(this);
    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    widget_->setRenderWindow(window_);
    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    renderer_->SetBackground(0.12, 0.12, 0.14);
    window_->AddRenderer(renderer_);
    for (int i = 0; i < 4; ++i) {
        meshes_[i] = lqapp::gimbal_part(i);
        polys_[i] = make_polydata(meshes_[i]);
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputData(polys_[i]);
        mapper->ScalarVisibilityOff();
        actors_[i] = vtkSmartPointer<vtkActor>::New();
        actors_[i]->SetMapper(mapper);
        actors_[i]->GetProperty()->SetColor(kColors[i][0], kColors[i][1], kColors[i][2]);
        renderer_->AddActor(actors_[i]);
    }
    label_ = vtkSmartPointer<vtkTextActor>::New();
    label_->GetTextProperty()->SetFontSize(16);
    label_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label_->GetPositionCoordinate()->SetValue(0.03, 0.03);
    renderer_->AddViewProp(label_);
    vtkCamera* cam = renderer_->GetActiveCamera();
    cam->SetPosition(4.5, -6.5, 4.0);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 0, 1);
    renderer_->ResetCamera();
    layout->addWidget(widget_);
    setMinimumSize(200, 200);
}

GimbalView::~GimbalView() = default;

void GimbalView::show_angles(const std::array<double, 3>& angles, lq_euler conv)
{
    const GimbalPose pose = gimbal_pose(angles, conv, kLockTolRad);
    for (std::size_t i = 0; i < 4; ++i) {
        rotate_into(meshes_[i], pose.part[i], polys_[i], nullptr);
        const double* c = (pose.locked && i < 3) ? kLockColor : kColors[i];
        actors_[i]->GetProperty()->SetColor(c[0], c[1], c[2]);
    }
    const QString text = QString::asprintf("%s  %+.1f°  %+.1f°  %+.1f°%s", lq_euler_name(conv), angles[0] * kDeg,
                                           angles[1] * kDeg, angles[2] * kDeg,
                                           pose.locked ? "\nGIMBAL LOCK: two rings share one axis" : "");
    label_->SetInput(text.toUtf8().constData());
    label_->GetTextProperty()->SetColor(pose.locked ? 1.0 : 0.9, pose.locked ? 0.5 : 0.9, pose.locked ? 0.1 : 0.9);
    if (isVisible()) window_->Render();
}

}  // namespace quatviewer
