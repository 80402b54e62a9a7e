// Plots of the scene over its whole time range (VTK charts): the angular
// speed of each view's scheme, and the angle between the first two views'
// orientations, with a vertical cursor at the current time.
#pragma once

#include "scene_model.h"

#include <vtkSmartPointer.h>

#include <QElapsedTimer>
#include <QWidget>

#include <vector>

class QVTKOpenGLNativeWidget;
class vtkChartXY;
class vtkContextView;
class vtkGenericOpenGLRenderWindow;
class vtkTable;

namespace quatviewer {

// The sampled curves, without any drawing (also what the tests check).
struct PlotCurves {
    std::vector<double> time;                 // sample times
    std::vector<std::vector<double>> speed;   // per view: angular speed, deg/s
    std::vector<double> separation;           // angle between views 0 and 1, deg (empty for one view)
};
// `samples` ≥ 2 evenly spaced times over the track; the speed at sample i
// is the angle between the orientations at i and i+1 over their time step
// (the last sample repeats the previous value).
PlotCurves compute_curves(const SceneModel& model, std::size_t samples);

class Plots : public QWidget {
    Q_OBJECT
public:
    // `model` must outlive the widget.
    Plots(const SceneModel& model, QWidget* parent = nullptr);
    ~Plots() override;

    // Recomputes the curves (keys, schemes or mesh changed).
    void refresh();
    // Moves the time cursor; redraws at most 20 times a second unless
    // redraw_now (paused: every step must show).
    void set_cursor(double t, bool redraw_now);

private:
    const SceneModel& model_;
    QVTKOpenGLNativeWidget* widget_;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    vtkSmartPointer<vtkContextView> view_;
    vtkSmartPointer<vtkChartXY> chart_;
    vtkSmartPointer<vtkTable> cursor_;
    double y_max_ = 1;
    QElapsedTimer redraw_clock_;
};

}  // namespace quatviewer
