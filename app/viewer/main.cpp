// quat-viewer: argument parsing, then either a headless export (screenshot,
// frames, video) or the window. Everything that can be checked without a
// display — arguments, mesh and scene files — is checked first, so those
// errors look the same on a desktop, under xvfb-run and on a build machine.
#include "command_line.h"
#include "display_check.h"
#include "export_run.h"
#include "main_window.h"

#include <QApplication>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <clocale>
#include <cstdio>

using namespace quatviewer;

int main(int argc, char** argv)
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
    const ParseOutcome parsed = parse_command_line(arguments);
    if (parsed.action == ParseOutcome::ExitNow) {
        if (!parsed.output.isEmpty()) std::fputs(parsed.output.toLocal8Bit().constData(), stdout);
        if (!parsed.error.isEmpty()) std::fprintf(stderr, "quat-viewer: %s\n", parsed.error.toLocal8Bit().constData());
        return parsed.exit_status;
    }
    const Options& options = parsed.options;

    SceneModel model;
    const std::string problem = build_scene(options, model);
    if (!problem.empty()) {
        std::fprintf(stderr, "quat-viewer: %s\n", problem.c_str());
        return kExitBadUsage;
    }

    std::string why;
    if (!display_reachable(why)) {
        std::fprintf(stderr, "%s\n", no_display_message(why).c_str());
        return kExitNoDisplay;
    }

    if (options.headless()) return run_headless(options, model);

    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    // Qt adopts the user's locale for C functions; number parsing in the
    // shared code and VTK expects the C locale's decimal point.
    std::setlocale(LC_NUMERIC, "C");
    QApplication::setOrganizationName("libquat");
    QApplication::setApplicationName("quat-viewer");
    QApplication::setApplicationVersion(lq_version_string());

    MainWindow window(std::move(model), options);
    window.resize(options.width, options.height);
    window.show();
    int status = kExitOk;
    if (options.quit_after)
        QTimer::singleShot(static_cast<int>(*options.quit_after * 1000.0), &app, [&] {
            if (!options.grab_window.isEmpty() && !window.grab().save(options.grab_window, "PNG")) {
                std::fprintf(stderr, "quat-viewer: %s: could not write the PNG\n",
                             options.grab_window.toLocal8Bit().constData());
                status = kExitFailure;
            }
            QApplication::quit();
        });
    const int loop = app.exec();
    return loop != 0 ? loop : status;
}
