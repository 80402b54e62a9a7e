#include "scene_view.h"

#include "mesh_to_vtk.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <libquat/dispatch.h>

#include <cstdio>

namespace quatviewer {
namespace {

constexpr std::size_t kTrailSamples = 240;

std::string fmt(const char* format, double a)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, format, a);
    return buf;
}

}  // namespace

SceneView::SceneView(const SceneModel& model, std::size_t view, vtkCamera* shared_camera)
    : model_(model), view_(view)
{
    renderer_ = vtkSmartPointer<vtkRenderer>::New();
    renderer_->SetActiveCamera(shared_camera);
    renderer_->SetBackground(0.13, 0.14, 0.17);
    renderer_->SetBackground2(0.30, 0.32, 0.38);
    renderer_->GradientBackgroundOn();

    mesh_actor_ = vtkSmartPointer<vtkActor>::New();
    mesh_actor_->GetProperty()->SetAmbient(0.25);
    mesh_actor_->GetProperty()->SetDiffuse(0.75);
    mesh_actor_->GetProperty()->SetSpecular(0.15);
    renderer_->AddActor(mesh_actor_);

    trail_ = vtkSmartPointer<vtkPolyData>::New();
    auto trail_mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    trail_mapper->SetInputData(trail_);
    trail_actor_ = vtkSmartPointer<vtkActor>::New();
    trail_actor_->SetMapper(trail_mapper);
    trail_actor_->GetProperty()->SetColor(1.0, 0.55, 0.1);
    trail_actor_->GetProperty()->SetLineWidth(3);
    trail_actor_->GetProperty()->SetLighting(false);
    renderer_->AddActor(trail_actor_);

    label_ = vtkSmartPointer<vtkTextActor>::New();
    label_->GetTextProperty()->SetFontSize(22);
    label_->GetTextProperty()->SetColor(1, 1, 1);
    label_->GetTextProperty()->SetVerticalJustificationToTop();
    label_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label_->GetPositionCoordinate()->SetValue(0.03, 0.97);
    renderer_->AddViewProp(label_);

    footer_ = vtkSmartPointer<vtkTextActor>::New();
    footer_->GetTextProperty()->SetFontSize(14);
    footer_->GetTextProperty()->SetColor(0.85, 0.85, 0.85);
    footer_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    footer_->GetPositionCoordinate()->SetValue(0.03, 0.02);
    renderer_->AddViewProp(footer_);

    reload_mesh();
}

SceneView::~SceneView() = default;

vtkRenderer* SceneView::renderer() const
{
    return renderer_;
}

void SceneView::reload_mesh()
{
    poly_ = make_polydata(model_.mesh);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly_);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
    mesh_actor_->SetMapper(mapper);
}

void SceneView::set_trail_vertex(long long vertex)
{
    trail_vertex_ = vertex;
}

void SceneView::set_footer(const std::string& text)
{
    footer_extra_ = text;
    std::string s = "libquat rotate " + fmt("%.3f ms", last_rotate_seconds_ * 1e3) + " (" +
                    std::to_string(model_.mesh.vertex_count()) + " vertices, " + lq_isa_name(lq_isa_active()) + ")";
    if (!footer_extra_.empty()) s += "\n" + footer_extra_;
    footer_->SetInput(s.c_str());
}

double SceneView::update(double t)
{
    q_ = model_.orientation(view_, t);
    double seconds = 0;
    rotate_into(model_.mesh, q_, poly_, &seconds);
    last_rotate_seconds_ = seconds;
    const std::string scheme =
        view_ < model_.schemes.size() ? lqapp::scheme_label(model_.schemes[view_]) : std::string("(no scheme)");
    const std::string label = scheme + "\n" + fmt("t = %.3f s", t);
    label_->SetInput(label.c_str());
    set_footer(footer_extra_);
    update_trail(t);
    return seconds;
}

void SceneView::update_trail(double t)
{
    const long long v = trail_vertex_ == kTrailAuto ? static_cast<long long>(default_trail_vertex(model_.mesh))
                                                     : trail_vertex_;
    std::vector<float> pts;
    if (v >= 0) pts = trail_points(model_, view_, static_cast<std::size_t>(v), t, kTrailSamples);
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType n = static_cast<vtkIdType>(pts.size() / 3);
    for (vtkIdType i = 0; i < n; ++i) points->InsertNextPoint(pts[3 * i], pts[3 * i + 1], pts[3 * i + 2]);
    if (n >= 2) {
        lines->InsertNextCell(n);
        for (vtkIdType i = 0; i < n; ++i) lines->InsertCellPoint(i);
    }
    trail_->SetPoints(points);
    trail_->SetLines(lines);
    trail_->Modified();
    trail_actor_->SetVisibility(n >= 2);
}

}  // namespace quatviewer
