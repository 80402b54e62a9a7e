#include "main_window.h"

#include "export_run.h"
#include "gimbal_view.h"
#include "keyframe_editor.h"
#include "plots.h"
#include "readouts.h"
#include "scene_file.h"
#include "verify_runner.h"
#include "view_strip.h"

#include "common/builtin_meshes.h"
#include "common/presets.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDir>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkGenericOpenGLRenderWindow.h>

#include <cmath>

namespace quatviewer {
namespace {

constexpr int kSliderSteps = 1000;
constexpr int kMaxRecent = 8;

}  // namespace

MainWindow::MainWindow(SceneModel model, const Options& options, QWidget* parent)
    : QMainWindow(parent), model_(std::move(model)), trail_vertex_(options.trail_vertex)
{
    setWindowTitle("quat-viewer");
    setAcceptDrops(true);

    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(2, 2, 2, 2);
    vtk_widget_ = new QVTKOpenGLNativeWidget;
    vtk_widget_->setObjectName("scene_views");
    window_ = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    vtk_widget_->setRenderWindow(window_);
    vtk_widget_->setMinimumSize(320, 200);
    layout->addWidget(vtk_widget_, 1);
    layout->addWidget(build_transport());
    setCentralWidget(central);

    strip_ = std::make_unique<ViewStrip>(window_, model_);
    strip_->set_trail_vertex(trail_vertex_);
    verify_ = new VerifyRunner(this);
    connect(verify_, &VerifyRunner::finished, this,
            [this](const std::vector<VerifyOutcome>& outcomes) {
                statusBar()->showMessage("Verification finished", 4000);
                show_verify_dialog(this, outcomes);
            });

    build_docks();
    build_menus();
    status_ = new QLabel;
    statusBar()->addPermanentWidget(status_);

    connect(&clock_, &AnimationClock::time_changed, this, &MainWindow::show_time);
    connect(&clock_, &AnimationClock::playing_changed, this,
            [this](bool playing) { play_->setText(playing ? "Pause" : "Play"); });

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    clock_.set_loop(settings.value("playback/loop", true).toBool());
    loop_->setChecked(clock_.looping());
    speed_->setValue(settings.value("playback/speed", 1.0).toDouble());

    scene_changed(true);
    clock_.set_time(options.time ? *options.time : model_.start_time());
    if (!options.time) clock_.play();
}

MainWindow::~MainWindow() = default;

const ViewStrip& MainWindow::strip() const
{
    return *strip_;
}

QWidget* MainWindow::build_transport()
{
    auto* bar = new QWidget;
    auto* h = new QHBoxLayout(bar);
    h->setContentsMargins(4, 0, 4, 0);
    auto* back = new QPushButton("◀");
    back->setObjectName("step_back");
    back->setToolTip("Step back (Left)");
    play_ = new QPushButton("Play");
    play_->setObjectName("play");
    play_->setToolTip("Play / pause (Space)");
    auto* fwd = new QPushButton("▶");
    fwd->setObjectName("step_forward");
    fwd->setToolTip("Step forward (Right)");
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setObjectName("timeline");
    slider_->setRange(0, kSliderSteps);
    slider_->setToolTip("Scrub the timeline");
    time_label_ = new QLabel;
    time_label_->setObjectName("time_label");
    time_label_->setMinimumWidth(120);
    loop_ = new QCheckBox("Loop");
    loop_->setObjectName("loop");
    speed_ = new QDoubleSpinBox;
    speed_->setObjectName("speed");
    speed_->setRange(0.05, 20);
    speed_->setSingleStep(0.25);
    speed_->setSuffix("×");
    speed_->setValue(1);
    speed_->setToolTip("Playback speed");
    for (QWidget* w : {static_cast<QWidget*>(back), static_cast<QWidget*>(play_), static_cast<QWidget*>(fwd)})
        h->addWidget(w);
    h->addWidget(slider_, 1);
    h->addWidget(time_label_);
    h->addWidget(loop_);
    h->addWidget(new QLabel("Speed"));
    h->addWidget(speed_);
    for (QPushButton* b : {back, play_, fwd}) b->setFocusPolicy(Qt::NoFocus);
    connect(back, &QPushButton::clicked, &clock_, &AnimationClock::step_backward);
    connect(fwd, &QPushButton::clicked, &clock_, &AnimationClock::step_forward);
    connect(play_, &QPushButton::clicked, &clock_, &AnimationClock::toggle);
    connect(loop_, &QCheckBox::toggled, &clock_, &AnimationClock::set_loop);
    connect(speed_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), &clock_, &AnimationClock::set_speed);
    connect(slider_, &QSlider::sliderPressed, this, [this] {
        slider_moving_ = true;
        clock_.pause();
    });
    connect(slider_, &QSlider::sliderReleased, this, [this] { slider_moving_ = false; });
    // Every change of the value that show_time did not make (it blocks the
    // signal) came from the user — a drag, a click on the groove, a key or
    // the wheel — and scrubs: pause and go to that time.
    connect(slider_, &QSlider::valueChanged, this, [this](int v) {
        clock_.pause();
        clock_.set_time(clock_.start() + (clock_.end() - clock_.start()) * v / kSliderSteps);
    });
    return bar;
}

void MainWindow::build_docks()
{
    readouts_ = new Readouts;
    readouts_->setObjectName("readouts_panel");
    auto* rd = new QDockWidget("Views and readouts", this);
    rd->setObjectName("readouts");
    rd->setWidget(readouts_);
    addDockWidget(Qt::RightDockWidgetArea, rd);
    connect(readouts_, &Readouts::scheme_chosen, this, [this](int view, lqapp::SchemeSpec spec) {
        if (view < 0 || static_cast<std::size_t>(view) >= model_.schemes.size()) return;
        model_.schemes[static_cast<std::size_t>(view)] = spec;
        strip_->rebuild();
        plots_->refresh();
        show_time(clock_.time());
    });

    editor_ = new KeyframeEditor;
    editor_->setObjectName("keyframe_editor");
    auto* ed = new QDockWidget("Keyframes", this);
    ed->setObjectName("keyframes");
    ed->setWidget(editor_);
    addDockWidget(Qt::RightDockWidgetArea, ed);
    tabifyDockWidget(rd, ed);
    rd->raise();
    connect(editor_, &KeyframeEditor::track_edited, this, [this](const lqapp::Track& track) {
        if (!track.validate().empty()) return;
        model_.track = track;
        clock_.set_range(model_.start_time(), model_.end_time());
        plots_->refresh();
        show_time(clock_.time());
    });

    plots_ = new Plots(model_);
    plots_->setObjectName("plots_panel");
    auto* pd = new QDockWidget("Plots", this);
    pd->setObjectName("plots");
    pd->setWidget(plots_);
    plots_->setMinimumHeight(180);
    addDockWidget(Qt::BottomDockWidgetArea, pd);

    gimbal_ = new GimbalView;
    gimbal_->setObjectName("gimbal_panel");
    auto* gd = new QDockWidget("Gimbal", this);
    gd->setObjectName("gimbal");
    gd->setWidget(gimbal_);
    addDockWidget(Qt::BottomDockWidgetArea, gd);
    resizeDocks({pd, gd}, {3, 1}, Qt::Horizontal);
}

void MainWindow::build_menus()
{
    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&Open mesh…", this, [this] {
        QSettings s;
        const QString path = QFileDialog::getOpenFileName(this, "Open mesh", s.value("dirs/mesh").toString(),
                                                          "Meshes (*.obj *.off *.ply *.stl);;All files (*)");
        if (path.isEmpty()) return;
        s.setValue("dirs/mesh", QFileInfo(path).absolutePath());
        open_mesh(path);
    }, QKeySequence::Open)->setObjectName("action_open_mesh");
    QMenu* builtin = file->addMenu("Built-in &mesh");
    for (const std::string& name : lqapp::builtin_mesh_names()) {
        const QString n = QString::fromStdString(name);
        builtin->addAction(n, this, [this, n] { open_mesh(n); });
    }
    recent_menu_ = file->addMenu("&Recent files");
    recent_menu_->setObjectName("recent_menu");
    update_recent_menu();
    file->addSeparator();
    file->addAction("Open &scene…", this, [this] {
        QSettings s;
        const QString path = QFileDialog::getOpenFileName(this, "Open scene", s.value("dirs/scene").toString(),
                                                          "Scenes (*.json);;All files (*)");
        if (path.isEmpty()) return;
        s.setValue("dirs/scene", QFileInfo(path).absolutePath());
        open_scene(path);
    })->setObjectName("action_open_scene");
    file->addAction("Save scene &as…", this, &MainWindow::save_scene_dialog, QKeySequence::SaveAs)
        ->setObjectName("action_save_scene");
    file->addSeparator();
    file->addAction("Export s&creenshot…", this, &MainWindow::screenshot_dialog)->setObjectName("action_export_screenshot");
    file->addAction("Export &frames…", this, [this] { export_dialog(ExportKind::Frames); })
        ->setObjectName("action_export_frames");
    file->addAction("Export &video (Ogg Theora)…", this, [this] { export_dialog(ExportKind::Video); })
        ->setObjectName("action_export_video");
    file->addSeparator();
    file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

    QMenu* play = menuBar()->addMenu("&Playback");
    play->addAction("Play / pause", &clock_, &AnimationClock::toggle, QKeySequence(Qt::Key_Space))
        ->setObjectName("action_play_pause");
    play->addAction("Step forward", &clock_, &AnimationClock::step_forward, QKeySequence(Qt::Key_Right))
        ->setObjectName("action_step_forward");
    play->addAction("Step back", &clock_, &AnimationClock::step_backward, QKeySequence(Qt::Key_Left))
        ->setObjectName("action_step_back");
    play->addAction("Go to start", this, [this] { clock_.set_time(clock_.start()); }, QKeySequence(Qt::Key_Home));
    play->addAction("Go to end", this, [this] { clock_.set_time(clock_.end()); }, QKeySequence(Qt::Key_End));
    play->addAction("Toggle loop", this, [this] { loop_->toggle(); }, QKeySequence(Qt::Key_L));
    play->addAction("Faster", this, [this] { speed_->setValue(speed_->value() * 2); }, QKeySequence(Qt::Key_BracketRight));
    play->addAction("Slower", this, [this] { speed_->setValue(speed_->value() / 2); }, QKeySequence(Qt::Key_BracketLeft));
    play->addAction("Reset camera", this, [this] {
        strip_->reset_camera();
        window_->Render();
    }, QKeySequence(Qt::Key_R));

    QMenu* presets = menuBar()->addMenu("P&resets");
    const auto& all = lqapp::presets();
    for (std::size_t i = 0; i < all.size(); ++i) {
        QAction* a = presets->addAction(QString::fromStdString(all[i].title), this, [this, i] { apply_preset(i); });
        a->setToolTip(QString::fromStdString(all[i].description));
        a->setStatusTip(QString::fromStdString(all[i].description));
    }

    QMenu* tools = menuBar()->addMenu("&Tools");
    tools->addAction("&Verify with quat-verify (view A vs B)", this, &MainWindow::run_verify, QKeySequence(Qt::Key_V));

    QMenu* view = menuBar()->addMenu("&View");
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

    QMenu* help = menuBar()->addMenu("&Help");
    help->addAction("&About quat-viewer", this, &MainWindow::about);
    help->addAction("About &Qt", qApp, &QApplication::aboutQt);
}

void MainWindow::scene_changed(bool reset_camera)
{
    strip_->rebuild();
    if (reset_camera) strip_->reset_camera();
    readouts_->set_schemes(model_.schemes);
    editor_->set_track(model_.track);
    plots_->refresh();
    clock_.set_range(model_.start_time(), model_.end_time());
    setWindowTitle("quat-viewer — " + QFileInfo(QString::fromStdString(model_.mesh_source)).fileName());
    show_time(clock_.time());
}

void MainWindow::show_time(double t)
{
    const double frame_s = frame_clock_.isValid() ? static_cast<double>(frame_clock_.nsecsElapsed()) * 1e-9 : 0;
    frame_clock_.restart();
    if (clock_.playing() && frame_s > 0) frame_ms_ = 0.9 * frame_ms_ + 0.1 * frame_s * 1e3;
    const double rotate_s = strip_->show(t);
    const QString timing = QString::asprintf("frame %.1f ms · libquat rotate %.3f ms (%zu views × %zu vertices)",
                                             frame_ms_, rotate_s * 1e3, strip_->view_count(), model_.mesh.vertex_count());
    strip_->set_status(QString::asprintf("frame %.1f ms", frame_ms_).toStdString());
    window_->Render();
    status_->setText(timing);

    if (!slider_moving_) {
        const double len = clock_.end() - clock_.start();
        const QSignalBlocker block(slider_);
        slider_->setValue(len > 0 ? static_cast<int>(std::lround((t - clock_.start()) / len * kSliderSteps)) : 0);
    }
    time_label_->setText(QString::asprintf("%.3f / %.3f s", t, clock_.end()));

    std::vector<lq_quatd> q;
    for (std::size_t i = 0; i < strip_->view_count(); ++i) q.push_back(strip_->view(i).orientation());
    readouts_->show_orientations(q);
    plots_->set_cursor(t, !clock_.playing());

    // The gimbal follows the first Euler view; without one, the first
    // view's orientation in intrinsic XYZ.
    lq_euler conv = LQ_EULER_INTRINSIC_XYZ;
    bool found = false;
    for (const auto& s : model_.schemes)
        if (s.scheme == lqapp::Scheme::EulerLerp) {
            conv = s.convention;
            found = true;
            break;
        }
    std::array<double, 3> angles{0, 0, 0};
    if (found) {
        angles = lerped_euler(model_.track, conv, t);
    } else if (!q.empty()) {
        lq_quatd_to_euler(q.front(), conv, angles.data(), nullptr);
    }
    gimbal_->show_angles(angles, conv);
}

bool MainWindow::open_mesh(const QString& source)
{
    lqapp::Mesh mesh;
    try {
        mesh = load_mesh_source(source.toStdString());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Cannot open mesh", QString::fromLocal8Bit(e.what()));
        return false;
    }
    const std::string problem = lqapp::validate(mesh);
    if (!problem.empty()) {
        QMessageBox::warning(this, "Cannot open mesh", source + ": " + QString::fromStdString(problem));
        return false;
    }
    model_.mesh = std::move(mesh);
    model_.mesh_source = source.toStdString();
    model_.camera.valid = false;
    if (trail_vertex_ >= 0 && static_cast<std::size_t>(trail_vertex_) >= model_.mesh.vertex_count()) {
        trail_vertex_ = kTrailAuto;
        strip_->set_trail_vertex(trail_vertex_);
    }
    if (!lqapp::is_builtin_mesh(model_.mesh_source)) remember_recent(QFileInfo(source).absoluteFilePath());
    scene_changed(true);
    statusBar()->showMessage("Opened " + source, 4000);
    return true;
}

bool MainWindow::open_scene(const QString& path)
{
    const SceneParseResult r = read_scene_file(path);
    if (!r.ok) {
        QMessageBox::warning(this, "Cannot open scene", QString::fromStdString(r.error));
        return false;
    }
    SceneModel m;
    m.mesh_source = r.scene.mesh;
    m.track = r.scene.track;
    m.schemes = r.scene.schemes;
    m.camera = r.scene.camera;
    try {
        m.mesh = load_mesh_source(m.mesh_source);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, "Cannot open scene", path + ": " + QString::fromLocal8Bit(e.what()));
        return false;
    }
    const std::string problem = validate_model(m);
    if (!problem.empty()) {
        QMessageBox::warning(this, "Cannot open scene", path + ": " + QString::fromStdString(problem));
        return false;
    }
    model_ = std::move(m);
    remember_recent(QFileInfo(path).absoluteFilePath());
    scene_changed(true);
    return true;
}

void MainWindow::apply_preset(std::size_t index)
{
    const auto& all = lqapp::presets();
    if (index >= all.size()) return;
    model_ = scene_from_preset(all[index]);
    scene_changed(true);
    clock_.set_time(model_.start_time());
    clock_.play();
    statusBar()->showMessage(QString::fromStdString(all[index].description), 8000);
}

void MainWindow::remember_recent(const QString& path)
{
    QSettings s;
    QStringList recent = s.value("recent").toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent) recent.removeLast();
    s.setValue("recent", recent);
    update_recent_menu();
}

void MainWindow::update_recent_menu()
{
    // Not clear(): that deletes the actions at once, and this runs from
    // inside a recent entry's own triggered() when it reopens a file.
    for (QAction* a : recent_menu_->actions()) {
        recent_menu_->removeAction(a);
        a->deleteLater();
    }
    const QStringList recent = QSettings().value("recent").toStringList();
    for (const QString& path : recent)
        recent_menu_->addAction(path, this, [this, path] {
            if (path.endsWith(".json", Qt::CaseInsensitive)) open_scene(path);
            else open_mesh(path);
        });
    recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::save_scene_dialog()
{
    QSettings s;
    QString path = QFileDialog::getSaveFileName(this, "Save scene", s.value("dirs/scene").toString(), "Scenes (*.json)");
    if (path.isEmpty()) return;
    if (!path.endsWith(".json", Qt::CaseInsensitive)) path += ".json";
    s.setValue("dirs/scene", QFileInfo(path).absolutePath());
    const std::string problem = save_scene(path);
    if (!problem.empty()) QMessageBox::warning(this, "Cannot save scene", QString::fromStdString(problem));
}

std::string MainWindow::save_scene(const QString& path)
{
    SceneFile scene;
    scene.mesh = model_.mesh_source;
    scene.track = model_.track;
    scene.schemes = model_.schemes;
    scene.camera = strip_->camera_pose();
    const std::string problem = write_scene_file(path, scene);
    if (!problem.empty()) return problem;
    remember_recent(QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage("Saved " + path, 4000);
    return "";
}

ExportSettings MainWindow::export_settings() const
{
    ExportSettings settings;
    const QSize size = vtk_widget_->size() * vtk_widget_->devicePixelRatioF();
    settings.width = std::max(64, size.width() & ~1);
    settings.height = std::max(64, size.height() & ~1);
    settings.trail_vertex = trail_vertex_;
    settings.camera = strip_->camera_pose();
    return settings;
}

std::string MainWindow::export_screenshot_file(const QString& path)
{
    return export_screenshot(model_, export_settings(), clock_.time(), path);
}

std::string MainWindow::export_animation(ExportKind kind, const ExportOptions& options, std::size_t* frames_written)
{
    ExportSettings settings = export_settings();
    settings.width = options.width;
    settings.height = options.height;
    const double duration = options.whole_track ? model_.duration() : options.duration;
    return kind == ExportKind::Frames
               ? export_frames(model_, settings, options.fps, duration, options.output, frames_written)
               : export_video(model_, settings, options.fps, duration, options.output, frames_written);
}

void MainWindow::screenshot_dialog()
{
    clock_.pause();
    QSettings s;
    const QString path =
        QFileDialog::getSaveFileName(this, "Export screenshot", s.value("dirs/export").toString(), "PNG images (*.png)");
    if (path.isEmpty()) return;
    s.setValue("dirs/export", QFileInfo(path).absolutePath());
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const std::string problem = export_screenshot_file(path);
    QApplication::restoreOverrideCursor();
    if (!problem.empty()) QMessageBox::warning(this, "Export failed", QString::fromStdString(problem));
    else statusBar()->showMessage("Exported " + path, 4000);
}

void MainWindow::export_dialog(ExportKind kind)
{
    clock_.pause();
    QSettings s;
    ExportOptions fallback;
    const ExportSettings current = export_settings();
    fallback.width = current.width;
    fallback.height = current.height;
    fallback.duration = model_.duration();
    const QString dir = s.value("dirs/export", QDir::homePath()).toString();
    fallback.output = QDir(dir).filePath(kind == ExportKind::Frames ? "quat-viewer-frames" : "quat-viewer.ogv");
    ExportOptionsDialog dialog(kind, load_export_options(s, kind, fallback), model_.duration(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    const ExportOptions& options = dialog.options();
    save_export_options(s, kind, options);
    s.setValue("dirs/export", kind == ExportKind::Frames ? options.output : QFileInfo(options.output).absolutePath());
    QApplication::setOverrideCursor(Qt::WaitCursor);
    std::size_t frames = 0;
    const std::string problem = export_animation(kind, options, &frames);
    QApplication::restoreOverrideCursor();
    if (!problem.empty()) QMessageBox::warning(this, "Export failed", QString::fromStdString(problem));
    else statusBar()->showMessage(QString("Exported %1 frames to %2").arg(frames).arg(options.output), 4000);
}

void MainWindow::run_verify()
{
    if (model_.schemes.size() < 2) {
        QMessageBox::information(this, "Verify", "Verification compares view A with view B; this scene has one view.");
        return;
    }
    std::vector<VerifyJob> jobs;
    const double t = clock_.time();
    jobs.push_back({QString::asprintf("current frame (t = %.3f s)", t), model_.orientation(0, t), model_.orientation(1, t)});
    for (std::size_t k = 0; k < model_.track.keys.size(); ++k) {
        const double tk = model_.track.keys[k].time;
        jobs.push_back({QString::asprintf("key %zu (t = %.3f s)", k, tk), model_.orientation(0, tk), model_.orientation(1, tk)});
    }
    QString error;
    if (!verify_->start(find_quat_verify(QApplication::applicationDirPath()), model_.mesh_source, std::move(jobs), error)) {
        QMessageBox::warning(this, "Verify", error);
        return;
    }
    statusBar()->showMessage("Running quat-verify…");
}

void MainWindow::about()
{
    QMessageBox::about(
        this, "About quat-viewer",
        QString("<h3>quat-viewer %1</h3>"
                "<p>Animates a mesh with several rotation interpolation schemes side by side — SLERP against linear "
                "interpolation of Euler angles by default — so you can see why quaternions interpolate better, "
                "and measure it.</p>"
                "<p>Every frame the mesh is rotated by libquat's batch path (%2 here), not by a graphics transform.</p>"
                "<p>After Miller, <i>An Introduction to Quaternions and their Applications to Rotations in Computer "
                "Graphics</i> (2006), and Shoemake, <i>Animating rotation with quaternion curves</i> (1985).</p>")
            .arg(lq_version_string(), lq_isa_name(lq_isa_active())));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) return;
    const QString path = urls.front().toLocalFile();
    if (path.endsWith(".json", Qt::CaseInsensitive)) open_scene(path);
    else open_mesh(path);
    event->acceptProposedAction();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    s.setValue("playback/loop", clock_.looping());
    s.setValue("playback/speed", clock_.speed());
    clock_.pause();
    QMainWindow::closeEvent(event);
}

}  // namespace quatviewer
