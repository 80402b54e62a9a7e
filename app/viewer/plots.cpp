#include "plots.h"

#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace quatviewer {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr std::size_t kSamples = 400;

const unsigned char kColors[][3] = {{80, 170, 255}, {255, 120, 60}, {120, 220, 120}, {220, 120, 220},
                                    {240, 220, 80}, {120, 220, 220}, {200, 200, 200}, {255, 80, 120}};

vtkSmartPointer<vtkDoubleArray> column(const char* name, const std::vector<double>& v)
{
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), v[i]);
    return a;
}

}  // namespace

PlotCurves compute_curves(const SceneModel& model, std::size_t samples)
{
    PlotCurves c;
    samples = std::max<std::size_t>(samples, 2);
    const double t0 = model.start_time(), t1 = model.end_time();
    const std::size_t views = model.schemes.size();
    std::vector<std::vector<lq_quatd>> q(views);
    for (std::size_t i = 0; i < samples; ++i) {
        const double t = t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(samples - 1);
        c.time.push_back(t);
        for (std::size_t v = 0; v < views; ++v) q[v].push_back(model.orientation(v, t));
    }
    const double dt = (t1 - t0) / static_cast<double>(samples - 1);
    c.speed.resize(views);
    for (std::size_t v = 0; v < views; ++v) {
        for (std::size_t i = 0; i + 1 < samples; ++i)
            c.speed[v].push_back(dt > 0 ? lq_quatd_angular_distance(q[v][i], q[v][i + 1]) * kDeg / dt : 0);
        c.speed[v].push_back(c.speed[v].empty() ? 0 : c.speed[v].back());
    }
    if (views >= 2)
        for (std::size_t i = 0; i < samples; ++i) c.separation.push_back(lq_quatd_angular_distance(q[0][i], q[1][i]) * kDeg);
    return c;
}

Plots::Plots(const SceneModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    widget_ = new QVTKOpenGLNativeWidget(this);
    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    widget_->setRenderWindow(window_);
    view_ = vtkSmartPointer<vtkContextView>::New();
    view_->SetRenderWindow(window_);
    view_->GetRenderer()->SetBackground(0.1, 0.1, 0.12);
    chart_ = vtkSmartPointer<vtkChartXY>::New();
    view_->GetScene()->AddItem(chart_);
    chart_->SetShowLegend(true);
    chart_->GetAxis(vtkAxis::BOTTOM)->SetTitle("time (s)");
    chart_->GetAxis(vtkAxis::LEFT)->SetTitle("deg/s  |  deg");
    for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
        chart_->GetAxis(axis)->GetTitleProperties()->SetColor(0.9, 0.9, 0.9);
        chart_->GetAxis(axis)->GetLabelProperties()->SetColor(0.9, 0.9, 0.9);
    }
    chart_->GetLegend()->GetLabelProperties()->SetColor(0.1, 0.1, 0.1);
    layout->addWidget(widget_);
    cursor_ = vtkSmartPointer<vtkTable>::New();
    refresh();
}

Plots::~Plots() = default;

void Plots::refresh()
{
    chart_->ClearPlots();
    const PlotCurves c = compute_curves(model_, kSamples);
    auto table = vtkSmartPointer<vtkTable>::New();
    table->AddColumn(column("time", c.time));
    y_max_ = 1;
    std::vector<std::string> names;
    for (std::size_t v = 0; v < c.speed.size(); ++v) {
        names.push_back("speed " + std::string(1, static_cast<char>('A' + v)) + ": " + lqapp::scheme_label(model_.schemes[v]));
        table->AddColumn(column(names.back().c_str(), c.speed[v]));
        for (double s : c.speed[v]) y_max_ = std::max(y_max_, s);
    }
    if (!c.separation.empty()) {
        table->AddColumn(column("angle A-B (deg)", c.separation));
        for (double s : c.separation) y_max_ = std::max(y_max_, s);
    }
    for (vtkIdType col = 1; col < table->GetNumberOfColumns(); ++col) {
        vtkPlot* line = chart_->AddPlot(vtkChart::LINE);
        line->SetInputData(table, 0, col);
        const unsigned char* rgb = kColors[(col - 1) % 8];
        line->SetColor(rgb[0], rgb[1], rgb[2], 255);
        line->SetWidth(2.0);
        if (!c.separation.empty() && col == table->GetNumberOfColumns() - 1) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    cursor_ = vtkSmartPointer<vtkTable>::New();
    cursor_->AddColumn(column("t", {c.time.front(), c.time.front()}));
    cursor_->AddColumn(column("now", {0.0, y_max_}));
    vtkPlot* cursor = chart_->AddPlot(vtkChart::LINE);
    cursor->SetInputData(cursor_, 0, 1);
    cursor->SetColor(255, 255, 255, 200);
    cursor->SetWidth(1.0);
    chart_->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
    chart_->GetAxis(vtkAxis::LEFT)->SetRange(0, y_max_ * 1.05);
    chart_->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart_->GetAxis(vtkAxis::BOTTOM)->SetRange(c.time.front(), c.time.back());
    if (isVisible()) widget_->renderWindow()->Render();
}

void Plots::set_cursor(double t, bool redraw_now)
{
    cursor_->SetValue(0, 0, t);
    cursor_->SetValue(1, 0, t);
    cursor_->Modified();
    // A chart redraw costs more than the views' frame on a software GL; a
    // cursor at 20 Hz reads as smooth.
    if (!isVisible() || (!redraw_now && redraw_clock_.isValid() && redraw_clock_.elapsed() < 50)) return;
    redraw_clock_.restart();
    widget_->renderWindow()->Render();
}

}  // namespace quatviewer
