#include "export_run.h"

#include "view_strip.h"

#include <QDir>
#include <QFileInfo>

#include <vtkErrorCode.h>
#include <vtkOggTheoraWriter.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace quatviewer {
namespace {

// One off-screen render window with the scene's views, and the filter that
// reads its pixels back.
class OffscreenStage {
public:
    OffscreenStage(const SceneModel& model, const ExportSettings& s)
    {
        window_ = vtkSmartPointer<vtkRenderWindow>::New();
        window_->SetOffScreenRendering(1);
        window_->SetSize(s.width, s.height);
        window_->SetMultiSamples(0);  // deterministic pixels for comparisons
        strip_ = std::make_unique<ViewStrip>(window_, model);
        strip_->set_trail_vertex(s.trail_vertex);
        if (s.camera.valid) strip_->apply_camera(s.camera);
        grab_ = vtkSmartPointer<vtkWindowToImageFilter>::New();
        grab_->SetInput(window_);
        grab_->SetInputBufferTypeToRGB();
        grab_->ReadFrontBufferOff();
    }

    void render(double t)
    {
        strip_->show(t);
        window_->Render();
        grab_->Modified();
        grab_->Update();
    }

    vtkWindowToImageFilter* image() const { return grab_; }

private:
    vtkSmartPointer<vtkRenderWindow> window_;
    std::unique_ptr<ViewStrip> strip_;
    vtkSmartPointer<vtkWindowToImageFilter> grab_;
};

std::string check_writable_dir_of(const QString& path)
{
    const QFileInfo info(path);
    const QFileInfo dir(info.absolutePath());
    if (!dir.exists()) return path.toStdString() + ": folder " + dir.filePath().toStdString() + " does not exist";
    if (!dir.isWritable()) return path.toStdString() + ": folder is not writable";
    if (info.isDir()) return path.toStdString() + ": is a folder";
    return "";
}

std::string write_png(vtkWindowToImageFilter* image, const QString& path)
{
    auto writer = vtkSmartPointer<vtkPNGWriter>::New();
    writer->SetInputConnection(image->GetOutputPort());
    const QByteArray name = QFile::encodeName(path);
    writer->SetFileName(name.constData());
    writer->Write();
    if (writer->GetErrorCode() != vtkErrorCode::NoError || !QFileInfo(path).isFile())
        return path.toStdString() + ": could not write the PNG (" +
               vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode()) + ")";
    return "";
}

}  // namespace

std::vector<double> frame_times(double start, double duration, double fps)
{
    std::vector<double> t;
    if (!(fps > 0) || !(duration >= 0) || !std::isfinite(duration * fps)) return t;
    const auto last = static_cast<std::size_t>(std::floor(duration * fps + 1e-9));
    t.reserve(last + 1);
    for (std::size_t k = 0; k <= last; ++k) t.push_back(start + static_cast<double>(k) / fps);
    return t;
}

std::string export_screenshot(const SceneModel& model, const ExportSettings& settings, double t,
                              const QString& path)
{
    std::string problem = check_writable_dir_of(path);
    if (!problem.empty()) return problem;
    OffscreenStage stage(model, settings);
    stage.render(t);
    return write_png(stage.image(), path);
}

std::string export_frames(const SceneModel& model, const ExportSettings& settings, double fps, double duration,
                          const QString& dir, std::size_t* frames_written)
{
    if (frames_written) *frames_written = 0;
    if (!QDir().mkpath(dir)) return dir.toStdString() + ": cannot create the folder";
    OffscreenStage stage(model, settings);
    const std::vector<double> times = frame_times(model.start_time(), duration, fps);
    for (std::size_t k = 0; k < times.size(); ++k) {
        stage.render(times[k]);
        const QString name = QDir(dir).filePath(QString("frame_%1.png").arg(k, 4, 10, QChar('0')));
        const std::string problem = write_png(stage.image(), name);
        if (!problem.empty()) return problem;
        if (frames_written) *frames_written = k + 1;
    }
    return "";
}

std::string export_video(const SceneModel& model, const ExportSettings& settings, double fps, double duration,
                         const QString& path, std::size_t* frames_written)
{
    if (frames_written) *frames_written = 0;
    std::string problem = check_writable_dir_of(path);
    if (!problem.empty()) return problem;
    OffscreenStage stage(model, settings);
    stage.render(model.start_time());
    auto writer = vtkSmartPointer<vtkOggTheoraWriter>::New();
    writer->SetInputConnection(stage.image()->GetOutputPort());
    const QByteArray name = QFile::encodeName(path);
    writer->SetFileName(name.constData());
    writer->SetRate(static_cast<int>(std::lround(fps)));
    writer->SetQuality(2);
    writer->SetSubsampling(1);
    writer->Start();
    const std::vector<double> times = frame_times(model.start_time(), duration, fps);
    for (std::size_t k = 0; k < times.size(); ++k) {
        stage.render(times[k]);
        writer->Write();
        if (writer->GetError()) break;
        if (frames_written) *frames_written = k + 1;
    }
    writer->End();
    if (writer->GetError() || !QFileInfo(path).isFile() || QFileInfo(path).size() == 0)
        return path.toStdString() + ": could not write the Ogg Theora video";
    return "";
}

int run_headless(const Options& o, const SceneModel& model)
{
    ExportSettings s;
    s.width = o.width;
    s.height = o.height;
    s.trail_vertex = o.trail_vertex;
    s.camera = model.camera;
    const double duration = o.duration ? *o.duration : model.duration();
    const auto report = [](const std::string& problem) {
        std::fprintf(stderr, "quat-viewer: %s\n", problem.c_str());
        return kExitFailure;
    };
    if (!o.screenshot.isEmpty()) {
        const double t = o.time ? *o.time : model.start_time();
        const std::string problem = export_screenshot(model, s, t, o.screenshot);
        if (!problem.empty()) return report(problem);
        std::printf("quat-viewer: wrote %s (%dx%d, t = %g s)\n", o.screenshot.toLocal8Bit().constData(), s.width,
                    s.height, t);
    }
    if (!o.export_frames_dir.isEmpty()) {
        std::size_t n = 0;
        const auto start = std::chrono::steady_clock::now();
        const std::string problem = export_frames(model, s, o.fps, duration, o.export_frames_dir, &n);
        if (!problem.empty()) return report(problem);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("quat-viewer: wrote %zu frames to %s in %.2f s\n", n, o.export_frames_dir.toLocal8Bit().constData(),
                    secs);
    }
    if (!o.export_video.isEmpty()) {
        std::size_t n = 0;
        const std::string problem = export_video(model, s, o.fps, duration, o.export_video, &n);
        if (!problem.empty()) return report(problem);
        std::printf("quat-viewer: wrote %s (%zu frames, %g fps)\n", o.export_video.toLocal8Bit().constData(), n, o.fps);
    }
    return kExitOk;
}

}  // namespace quatviewer
