// The window: the views side by side (one render window, one viewport per
// scheme, one shared camera), the transport bar under them, docks with the
// readouts, plots, gimbal and keyframe editor, and the menus.
//
// Object names, so tests and tools can find the parts: scene_views (the
// render widget), play, step_back, step_forward, timeline (the slider),
// time_label, loop, speed; the docks readouts, keyframes, plots, gimbal
// holding readouts_panel, keyframe_editor, plots_panel, gimbal_panel; the
// actions action_open_mesh, action_open_scene, action_save_scene,
// action_export_screenshot, action_export_frames, action_export_video,
// action_play_pause, action_step_forward, action_step_back; recent_menu.
#pragma once

#include "animation_clock.h"
#include "command_line.h"
#include "export_options_dialog.h"
#include "scene_model.h"

#include <vtkSmartPointer.h>

#include <QElapsedTimer>
#include <QMainWindow>

#include <memory>
#include <string>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPushButton;
class QSlider;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;

namespace quatviewer {

struct ExportSettings;
class GimbalView;
class KeyframeEditor;
class Plots;
class Readouts;
class VerifyRunner;
class ViewStrip;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    MainWindow(SceneModel model, const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    // Loads a mesh file or built-in; on failure shows the reason in a
    // message box and keeps the current scene. Returns success.
    bool open_mesh(const QString& source);
    // Loads a scene file; on failure shows the reason in a message box and
    // keeps the current scene. Returns success.
    bool open_scene(const QString& path);

    // The workers behind the File menu's dialogs, which only ask for a path
    // or options and then call these. Each returns "" on success, else the
    // reason (shown by the menu handler, not here).
    // Writes the scene — mesh source, keys, schemes and the current camera
    // — to `path` as given, and adds it to the recent files.
    std::string save_scene(const QString& path);
    // The current time, rendered off-screen at the views' size, to a PNG.
    std::string export_screenshot_file(const QString& path);
    // Frames or video with `options` (duration = the track's when
    // options.whole_track), from the track's start, through export_run.h.
    std::string export_animation(ExportKind kind, const ExportOptions& options,
                                 std::size_t* frames_written = nullptr);

    // Read-only views of the state, for tests and tools.
    const SceneModel& model() const { return model_; }
    const AnimationClock& clock() const { return clock_; }
    const ViewStrip& strip() const;

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void build_menus();
    QWidget* build_transport();
    void build_docks();
    void scene_changed(bool reset_camera);
    void show_time(double t);
    void apply_preset(std::size_t index);
    void remember_recent(const QString& path);
    void update_recent_menu();
    void save_scene_dialog();
    void screenshot_dialog();
    void export_dialog(ExportKind kind);
    ExportSettings export_settings() const;
    void run_verify();
    void about();

    SceneModel model_;
    long long trail_vertex_;
    QVTKOpenGLNativeWidget* vtk_widget_ = nullptr;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
    std::unique_ptr<ViewStrip> strip_;
    AnimationClock clock_;
    QSlider* slider_ = nullptr;
    QLabel* time_label_ = nullptr;
    QPushButton* play_ = nullptr;
    QCheckBox* loop_ = nullptr;
    QDoubleSpinBox* speed_ = nullptr;
    QLabel* status_ = nullptr;
    Readouts* readouts_ = nullptr;
    Plots* plots_ = nullptr;
    GimbalView* gimbal_ = nullptr;
    KeyframeEditor* editor_ = nullptr;
    VerifyRunner* verify_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QElapsedTimer frame_clock_;
    double frame_ms_ = 0;
    bool slider_moving_ = false;
};

}  // namespace quatviewer
