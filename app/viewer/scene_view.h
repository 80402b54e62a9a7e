// One view of the scene: a vtkRenderer (a viewport of a shared render
// window) with the mesh as one scheme rotates it, a label (scheme, time),
// a footer (what libquat's rotation cost) and the trail of one vertex.
//
// The mesh actor has no transform: every update rotates the vertices and
// normals with lq_batchf_rotate into the polydata's own buffers.
#pragma once

#include "scene_model.h"

#include <vtkSmartPointer.h>

#include <cstddef>
#include <string>

class vtkActor;
class vtkCamera;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace quatviewer {

// What trail a view draws: kTrailAuto = default_trail_vertex(mesh),
// kTrailNone = no trail, else the vertex index.
constexpr long long kTrailAuto = -1;
constexpr long long kTrailNone = -2;

class SceneView {
public:
    // `model` must outlive the view; `view` indexes model.schemes.
    SceneView(const SceneModel& model, std::size_t view, vtkCamera* shared_camera);
    ~SceneView();
    SceneView(const SceneView&) = delete;
    SceneView& operator=(const SceneView&) = delete;

    vtkRenderer* renderer() const;
    std::size_t index() const { return view_; }

    // The orientation shown by the last update().
    lq_quatd orientation() const { return q_; }

    void set_trail_vertex(long long vertex);
    // Rotates the mesh for time t, updates label and trail. Returns the
    // seconds libquat spent rotating (the batch calls alone).
    double update(double t);
    // Rebuilds the polydata after the model's mesh changed.
    void reload_mesh();
    // Second line of the footer (the strip writes frame timings here).
    void set_footer(const std::string& text);

private:
    void update_trail(double t);

    const SceneModel& model_;
    std::size_t view_;
    long long trail_vertex_ = kTrailAuto;
    lq_quatd q_{1, 0, 0, 0};
    vtkSmartPointer<vtkRenderer> renderer_;
    vtkSmartPointer<vtkPolyData> poly_;
    vtkSmartPointer<vtkActor> mesh_actor_;
    vtkSmartPointer<vtkPolyData> trail_;
    vtkSmartPointer<vtkActor> trail_actor_;
    vtkSmartPointer<vtkTextActor> label_;
    vtkSmartPointer<vtkTextActor> footer_;
    std::string footer_extra_;
    double last_rotate_seconds_ = 0;
};

}  // namespace quatviewer
