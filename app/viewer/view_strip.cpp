#include "view_strip.h"

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <algorithm>
#include <cmath>

namespace quatviewer {

ViewStrip::ViewStrip(vtkRenderWindow* window, const SceneModel& model) : window_(window), model_(model)
{
    camera_ = vtkSmartPointer<vtkCamera>::New();
    rebuild();
    reset_camera();
}

ViewStrip::~ViewStrip()
{
    for (const auto& v : views_) window_->RemoveRenderer(v->renderer());
}

void ViewStrip::rebuild()
{
    for (const auto& v : views_) window_->RemoveRenderer(v->renderer());
    views_.clear();
    const std::size_t n = model_.schemes.size();
    for (std::size_t i = 0; i < n; ++i) {
        auto view = std::make_unique<SceneView>(model_, i, camera_);
        view->set_trail_vertex(trail_vertex_);
        const double x0 = static_cast<double>(i) / static_cast<double>(n);
        const double x1 = static_cast<double>(i + 1) / static_cast<double>(n);
        view->renderer()->SetViewport(x0, 0, x1, 1);
        window_->AddRenderer(view->renderer());
        views_.push_back(std::move(view));
    }
}

double ViewStrip::show(double t)
{
    double total = 0;
    for (const auto& v : views_) total += v->update(t);
    fit_clipping_range();
    return total;
}

void ViewStrip::fit_clipping_range()
{
    // One range from the sphere the rotating mesh can reach, not from each
    // renderer's current props: the camera is shared, and views that show
    // the same orientation must render the same depth values.
    double r = lqapp::bounds_of(model_.mesh).radius;
    if (!(r > 0)) r = 1;
    double p[3];
    camera_->GetPosition(p);
    const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double margin = 1.3 * r;
    camera_->SetClippingRange(std::max(d - margin, 1e-3 * (d + margin)), d + margin);
}

void ViewStrip::set_status(const std::string& text)
{
    if (!views_.empty()) views_.front()->set_footer(text);
}

void ViewStrip::set_trail_vertex(long long vertex)
{
    trail_vertex_ = vertex;
    for (const auto& v : views_) v->set_trail_vertex(vertex);
}

void ViewStrip::reset_camera()
{
    if (model_.camera.valid) {
        apply_camera(model_.camera);
        return;
    }
    double r = lqapp::bounds_of(model_.mesh).radius;
    if (!(r > 0)) r = 1;
    // Rotations are about the origin, so the mesh can reach any point of
    // the sphere of radius r around it: frame that sphere, not the box.
    const double dir[3] = {0.55, -0.75, 0.45};
    const double len = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    const double angle = 30.0;
    const double dist = 1.4 * r / std::sin(angle * 0.5 * 3.14159265358979323846 / 180.0);
    CameraPose pose;
    pose.valid = true;
    for (int i = 0; i < 3; ++i) pose.position[i] = dir[i] / len * dist;
    pose.focal_point = {0, 0, 0};
    pose.view_up = {0, 0, 1};
    pose.view_angle_deg = angle;
    apply_camera(pose);
}

vtkCamera* ViewStrip::camera() const
{
    return camera_;
}

CameraPose ViewStrip::camera_pose() const
{
    CameraPose pose;
    pose.valid = true;
    camera_->GetPosition(pose.position.data());
    camera_->GetFocalPoint(pose.focal_point.data());
    camera_->GetViewUp(pose.view_up.data());
    pose.view_angle_deg = camera_->GetViewAngle();
    return pose;
}

void ViewStrip::apply_camera(const CameraPose& pose)
{
    camera_->SetPosition(pose.position.data());
    camera_->SetFocalPoint(pose.focal_point.data());
    camera_->SetViewUp(pose.view_up.data());
    camera_->SetViewAngle(pose.view_angle_deg);
    camera_->OrthogonalizeViewUp();
    fit_clipping_range();
}

}  // namespace quatviewer
