// quat-viewer rendering, run as a process under X (run_with_display.sh
// provides Xvfb): screenshots, exported frames and video, and the window.
#include "viewer_process.h"

#include <QDir>
#include <QFile>
#include <QImage>

#include <gtest/gtest.h>

using viewer_test::run_viewer;
using viewer_test::RunResult;
using viewer_test::ScratchDir;

namespace {

constexpr int kW = 800, kH = 450;  // two views of 400 × 450

// The default scene (preset "book") has keys at t = 0, 1.5, 3, 4.5 s.
constexpr double kKeyTime = 1.5;
constexpr double kMidTime = 0.75;
constexpr double kEndTime = 4.5;

QImage screenshot(const ScratchDir& dir, const QString& name, double t, QStringList extra = {})
{
    const QString out = dir.path(name);
    QStringList args = {"--time", QString::number(t), "--screenshot", out, "--size", QString("%1x%2").arg(kW).arg(kH)};
    args += extra;
    const RunResult r = run_viewer(args);
    EXPECT_TRUE(r.started);
    EXPECT_FALSE(r.crashed) << r.err;
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return QImage(out);
}

// Fraction of pixels that differ (any channel by more than 24 of 255)
// between the left and the right view, over the rows between the labels
// (top) and the timing footer (bottom), which legitimately differ.
double left_right_difference(const QImage& img)
{
    const int half = img.width() / 2;
    const int y0 = img.height() * 18 / 100, y1 = img.height() * 88 / 100;
    long differ = 0, total = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < half; ++x) {
            const QRgb a = img.pixel(x, y), b = img.pixel(x + half, y);
            const int d = std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                                    std::abs(qBlue(a) - qBlue(b))});
            differ += d > 24;
            ++total;
        }
    return static_cast<double>(differ) / static_cast<double>(total);
}

double region_difference(const QImage& a, const QImage& b)
{
    long differ = 0, total = 0;
    for (int y = a.height() * 18 / 100; y < a.height() * 88 / 100; ++y)
        for (int x = 0; x < a.width() / 2; ++x) {
            differ += a.pixel(x, y) != b.pixel(x, y);
            ++total;
        }
    return static_cast<double>(differ) / static_cast<double>(total);
}

// How many pixels differ from the background's colour range: the mesh is
// in the picture.
double non_background(const QImage& img)
{
    long n = 0, total = 0;
    for (int y = img.height() / 5; y < img.height() * 4 / 5; ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QRgb p = img.pixel(x, y);
            // The background is a grey gradient: r, g, b within a few counts.
            n += std::abs(qRed(p) - qBlue(p)) > 30 || std::abs(qRed(p) - qGreen(p)) > 30;
            ++total;
        }
    return static_cast<double>(n) / static_cast<double>(total);
}

}  // namespace

TEST(ViewerRender, ScreenshotsHaveTheRequestedSizeAndShowTheMesh)
{
    ScratchDir dir;
    const QImage start = screenshot(dir, "start.png", 0);
    const QImage end = screenshot(dir, "end.png", kEndTime);
    ASSERT_FALSE(start.isNull());
    ASSERT_FALSE(end.isNull());
    EXPECT_EQ(start.width(), kW);
    EXPECT_EQ(start.height(), kH);
    EXPECT_EQ(end.size(), start.size());
    EXPECT_GT(non_background(start), 0.05) << "the coloured book should cover part of the picture";
    // Home and finish are 180° apart about z: the pictures differ.
    EXPECT_GT(region_difference(start, end), 0.05);
}

TEST(ViewerRender, ViewsDifferBetweenKeysAndAgreeAtKeys)
{
    ScratchDir dir;
    const QImage mid = screenshot(dir, "mid.png", kMidTime);
    const QImage key = screenshot(dir, "key.png", kKeyTime, {"--trail", "none"});
    const QImage start = screenshot(dir, "start.png", 0);
    ASSERT_FALSE(mid.isNull());
    ASSERT_FALSE(key.isNull());
    ASSERT_FALSE(start.isNull());
    // SLERP and Euler lerp leave the keys along different paths ...
    EXPECT_GT(left_right_difference(mid), 0.02);
    // ... and meet at every key (rounding may move an edge pixel or two).
    EXPECT_LT(left_right_difference(key), 0.002);
    EXPECT_LT(left_right_difference(start), 0.002);
}

TEST(ViewerRender, ExportFramesWritesOneFramePerStep)
{
    ScratchDir dir;
    const QString frames = dir.path("frames");
    // 1 s at 4 fps: t = 0, 0.25, 0.5, 0.75, 1.0 → five frames.
    const RunResult r = run_viewer({"--export-frames", frames, "--fps", "4", "--duration", "1", "--size", "320x240"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (int k = 0; k < 5; ++k) {
        const QString name = QDir(frames).filePath(QString("frame_%1.png").arg(k, 4, 10, QChar('0')));
        const QImage img(name);
        ASSERT_FALSE(img.isNull()) << name.toStdString();
        EXPECT_EQ(img.width(), 320);
        EXPECT_EQ(img.height(), 240);
    }
    EXPECT_FALSE(QFile::exists(QDir(frames).filePath("frame_0005.png")));
    // The first and the last frame are different moments.
    EXPECT_NE(QImage(QDir(frames).filePath("frame_0000.png")), QImage(QDir(frames).filePath("frame_0004.png")));
}

TEST(ViewerRender, ExportVideoWritesOggTheora)
{
    ScratchDir dir;
    const QString video = dir.path("clip.ogv");
    const RunResult r = run_viewer({"--export-video", video, "--fps", "8", "--duration", "0.5", "--size", "320x240"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    QFile f(video);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray head = f.read(64);
    EXPECT_TRUE(head.startsWith("OggS")) << "not an Ogg stream";
    EXPECT_TRUE(head.contains("theora")) << "first page is not a Theora header";
}

TEST(ViewerRender, ExportIntoAMissingFolderFailsWithAMessage)
{
    ScratchDir dir;
    const RunResult r = run_viewer({"--screenshot", dir.path("no/such/folder/x.png"), "--size", "320x240"});
    EXPECT_FALSE(r.crashed);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

TEST(ViewerRender, MeshFileAndOtherSchemesRender)
{
    ScratchDir dir;
    // A tetrahedron in OFF, off-centre on purpose: the viewer centres it.
    const QString mesh = dir.path("tetra.off");
    QFile f(mesh);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("OFF\n4 4 0\n10 10 10\n11 10 10\n10 11 10\n10 10 11\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    f.close();
    const QImage img = screenshot(dir, "tetra.png", 0.5, {mesh, "--scheme", "squad", "--scheme", "nlerp", "--scheme", "euler:ZYX"});
    ASSERT_FALSE(img.isNull());
    EXPECT_EQ(img.width(), kW);
    EXPECT_GT(non_background(img), 0.005) << "the tetrahedron should be in view";
}

TEST(ViewerRender, WindowStartsShowsTheViewsAndQuits)
{
    ScratchDir dir;
    const QString grab = dir.path("window.png");
    const RunResult r = run_viewer({"--quit-after", "2.5", "--size", "1200x800", "--grab-window", grab});
    EXPECT_TRUE(r.started);
    EXPECT_FALSE(r.crashed) << r.err;
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const QImage img(grab);
    ASSERT_FALSE(img.isNull()) << "the window picture was not written";
    EXPECT_GE(img.width(), 600);
    EXPECT_GE(img.height(), 400);
    EXPECT_GT(non_background(img), 0.01) << "the book should be visible in the window";
}
