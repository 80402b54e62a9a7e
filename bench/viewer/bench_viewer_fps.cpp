// quat-viewer's frame rate in its real window: the default scene's two
// views (SLERP, Euler lerp) showing a built-in torus of about 100 k
// triangles. Two measurements, each the median over N frames:
//   playback  the window plays (its 16 ms animation timer); the interval
//             between successive frames, as a user watching sees it
//             (at most 62.5 frames/s by the timer);
//   scrub     the timeline slider moved one step per frame, as fast as the
//             window can follow (no timer), with the plots and gimbal
//             redrawn every frame as they are when paused.
// Needs an X display (run under xvfb-run -a to measure Mesa's software
// renderer). Settings go to a temporary folder, not the user's.
//
//   bench_viewer_fps [--frames N] [--detail D] [--size WxH] [--samples S] [--views-only]
//
// --samples sets VTK's global maximum of multisamples before the window
// exists (default: VTK's own, 8), to show what antialiasing costs a
// software renderer. --views-only hides the docks (plots, gimbal,
// readouts, keyframes), leaving the views' own cost.
#include "display_check.h"
#include "main_window.h"
#include "view_strip.h"

#include "common/builtin_meshes.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSettings>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkOpenGLRenderWindow.h>

#include <algorithm>
#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace quatviewer;

namespace {

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void pump_for(int ms)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) QApplication::processEvents(QEventLoop::AllEvents, 5);
}

}  // namespace

int main(int argc, char** argv)
{
    int frames = 300, detail = 7, width = 1280, height = 720, samples = -1;
    bool views_only = false;
    for (int i = 1; i < argc; ++i) {
        const bool more = i + 1 < argc;
        if (!std::strcmp(argv[i], "--frames") && more) frames = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--detail") && more) detail = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--views-only")) views_only = true;
        else if (!std::strcmp(argv[i], "--samples") && more) samples = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--size") && more && std::sscanf(argv[i + 1], "%dx%d", &width, &height) == 2) ++i;
        else {
            std::fprintf(stderr, "usage: bench_viewer_fps [--frames N] [--detail D] [--size WxH] [--samples S] [--views-only]\n");
            return 2;
        }
    }
    if (frames < 20 || detail < 1 || detail > lqapp::kMaxBuiltinDetail || width < 64 || height < 64) {
        std::fprintf(stderr, "bench_viewer_fps: need --frames >= 20, --detail 1..%d, --size >= 64x64\n",
                     lqapp::kMaxBuiltinDetail);
        return 2;
    }
    std::string why;
    if (!display_reachable(why)) {
        std::fprintf(stderr, "%s\n", no_display_message(why).c_str());
        return 3;
    }

    if (samples >= 0) vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(samples);
    QTemporaryDir settings_dir;
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setOrganizationName("libquat-bench");
    QApplication::setApplicationName("bench_viewer_fps");

    Options options;
    options.time = 0;  // start paused
    SceneModel model;
    const std::string problem = build_scene(options, model);
    if (!problem.empty()) {
        std::fprintf(stderr, "bench_viewer_fps: %s\n", problem.c_str());
        return 1;
    }
    model.mesh = lqapp::builtin_mesh("torus", detail);
    model.mesh_source = "torus";
    std::printf("mesh: torus detail %d, %zu triangles, %zu vertices; %zu views; window %dx%d; multisamples %d;%s ISA %s\n", detail,
                model.mesh.triangle_count(), model.mesh.vertex_count(), model.schemes.size(), width, height,
                vtkOpenGLRenderWindow::GetGlobalMaximumNumberOfMultiSamples(), views_only ? " docks hidden;" : "", lq_isa_name(lq_isa_active()));

    MainWindow window(std::move(model), options);
    window.resize(width, height);
    if (views_only)
        for (QDockWidget* d : window.findChildren<QDockWidget*>()) d->hide();
    window.show();
    pump_for(1000);  // mapped, first frames drawn, GL warmed up
    const auto* views = window.findChild<QVTKOpenGLNativeWidget*>("scene_views");
    if (views) std::printf("render area: %dx%d\n", views->width(), views->height());

    // Playback: intervals between the clock's frames.
    std::vector<double> intervals;
    QElapsedTimer wall;
    wall.start();
    qint64 last = -1;
    const auto connection = QObject::connect(&window.clock(), &AnimationClock::time_changed, [&](double) {
        const qint64 now = wall.nsecsElapsed();
        if (last >= 0) intervals.push_back(static_cast<double>(now - last) * 1e-6);
        last = now;
    });
    QAction* play = window.findChild<QAction*>("action_play_pause");
    play->trigger();
    QElapsedTimer guard;
    guard.start();
    while (static_cast<int>(intervals.size()) < frames && guard.elapsed() < 120000)
        QApplication::processEvents(QEventLoop::AllEvents, 5);
    play->trigger();
    QObject::disconnect(connection);

    // Scrub: one slider step per frame, the frame painted before the next.
    auto* slider = window.findChild<QSlider*>("timeline");
    std::vector<double> scrub;
    for (int i = 0; i < frames; ++i) {
        QElapsedTimer t;
        t.start();
        slider->setValue((i * 7) % (slider->maximum() + 1));
        QApplication::processEvents();
        scrub.push_back(static_cast<double>(t.nsecsElapsed()) * 1e-6);
    }

    const double play_ms = median(intervals), scrub_ms = median(scrub);
    std::printf("playback: %zu frames, median frame interval %.2f ms = %.1f frames/s (timer cap 62.5)\n",
                intervals.size(), play_ms, play_ms > 0 ? 1000.0 / play_ms : 0.0);
    std::printf("scrub:    %zu frames, median frame time %.2f ms = %.1f frames/s\n", scrub.size(), scrub_ms,
                scrub_ms > 0 ? 1000.0 / scrub_ms : 0.0);
    return 0;
}
