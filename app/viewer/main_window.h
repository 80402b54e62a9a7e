// The window: the views side by side (one render window, one viewport per
// scheme, one shared camera), the transport bar under them, docks with the
// readouts, plots, gimbal and keyframe editor, and the menus.
#pragma once

#include "animation_clock.h"
#include "command_line.h"
#include "scene_model.h"

#include <vtkSmartPointer.h>

#include <QElapsedTimer>
#include <QMainWindow>

#include <memory>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QPushButton;
class QSlider;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;

namespace quatviewer {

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
    bool open_scene(const QString& path);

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
    void export_dialog(int kind);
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
