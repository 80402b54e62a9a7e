// The views of a scene side by side in one render window (one viewport
// each, left to right), all looking through ONE shared vtkCamera, so any
// camera move shows every scheme from the same place.
#pragma once

#include "scene_model.h"
#include "scene_view.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class vtkCamera;
class vtkRenderWindow;

namespace quatviewer {

class ViewStrip {
public:
    // `model` must outlive the strip.
    ViewStrip(vtkRenderWindow* window, const SceneModel& model);
    ~ViewStrip();
    ViewStrip(const ViewStrip&) = delete;
    ViewStrip& operator=(const ViewStrip&) = delete;

    // Recreates the views after the model's mesh or schemes changed.
    void rebuild();

    // Updates every view for time t. Returns the seconds libquat spent
    // rotating the mesh in all views together.
    double show(double t);

    // Footer text under the rotation timing (e.g. frame time), first view.
    void set_status(const std::string& text);
    void set_trail_vertex(long long vertex);

    // The model's camera when it has one, else the default: looking at the
    // origin from the front-right and above, far enough for the bounding
    // sphere to fit.
    void reset_camera();
    CameraPose camera_pose() const;
    void apply_camera(const CameraPose& pose);
    vtkCamera* camera() const;

    std::size_t view_count() const { return views_.size(); }
    const SceneView& view(std::size_t i) const { return *views_[i]; }

    // Near and far planes that hold the sphere the mesh can sweep.
    void fit_clipping_range();

private:
    vtkRenderWindow* window_;
    const SceneModel& model_;
    vtkSmartPointer<vtkCamera> camera_;
    std::vector<std::unique_ptr<SceneView>> views_;
    long long trail_vertex_ = kTrailAuto;
};

}  // namespace quatviewer
