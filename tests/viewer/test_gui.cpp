// quat-viewer's window driven in-process with Qt Test: play, pause, step and
// scrub; the readouts against libquat; a scheme change; key editing in the
// keyframe editor (Euler ↔ axis–angle ↔ quaternion, add, remove, reorder);
// opening a malformed mesh (a message box, no crash, the old mesh kept);
// drag and drop; scene save and load; recent files; the docks; and the
// export options dialog. Needs X (run_with_display.sh provides Xvfb).
//
// Settings live in a private folder (QSettings::setPath to a temporary
// directory, under a test organisation), so a developer's quat-viewer
// settings are neither read nor changed.
#include "export_options_dialog.h"
#include "keyframe_editor.h"
#include "main_window.h"
#include "readouts.h"
#include "view_strip.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSlider>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QUrl>
#include <QVTKOpenGLNativeWidget.h>
#include <QtTest>

#include <vtkCamera.h>

#include <clocale>
#include <cmath>
#include <functional>
#include <memory>

using namespace quatviewer;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr int kWaitMs = 20000;  // generous: the CI machine is slow and shared

// The default scene (preset "book"): keys at 0, 1.5, 3, 4.5 s; view A
// SLERP, view B Euler lerp (extrinsic xyz); key 1 is (90, 60, 90)° xyz.
constexpr double kEnd = 4.5;

// Settings go to a folder of their own for the whole run.
QTemporaryDir* settings_dir()
{
    static QTemporaryDir dir;
    return &dir;
}

bool same_rotation(lq_quatd a, lq_quatd b, double tol)
{
    const double d = std::fabs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z);
    return d > 1 - tol;
}

QString describe(lq_quatd q)
{
    return QString::asprintf("(%.9f, %.9f, %.9f, %.9f)", q.w, q.x, q.y, q.z);
}

// SLERP halfway between a and b (dot ≥ 0) is their normalised sum: an
// independent formula for the check.
lq_quatd half_way(lq_quatd a, lq_quatd b)
{
    const double s = (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) < 0 ? -1 : 1;
    lq_quatd m{a.w + s * b.w, a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
    const double n = std::sqrt(m.w * m.w + m.x * m.x + m.y * m.y + m.z * m.z);
    return {m.w / n, m.x / n, m.y / n, m.z / n};
}

// The quaternion a readout shows ("quat   w +0.70711  x ...").
bool readout_quat(const QString& text, lq_quatd& q)
{
    static const QRegularExpression re(
        "w ([-+]\\d+\\.\\d+)\\s+x ([-+]\\d+\\.\\d+)\\s+y ([-+]\\d+\\.\\d+)\\s+z ([-+]\\d+\\.\\d+)");
    const QRegularExpressionMatch m = re.match(text);
    if (!m.hasMatch()) return false;
    q = {m.captured(1).toDouble(), m.captured(2).toDouble(), m.captured(3).toDouble(), m.captured(4).toDouble()};
    return true;
}

// Fraction of pixels that differ by more than 24 of 255 in a channel
// between the left and right halves, over the rows between the labels
// (top) and the timing footer (bottom), which legitimately differ.
double left_right_difference(const QImage& img)
{
    const int half = img.width() / 2;
    long differ = 0, total = 0;
    for (int y = img.height() * 20 / 100; y < img.height() * 80 / 100; ++y)
        for (int x = 0; x < half; ++x) {
            const QRgb a = img.pixel(x, y), b = img.pixel(x + half, y);
            const int d = std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                                    std::abs(qBlue(a) - qBlue(b))});
            differ += d > 24;
            ++total;
        }
    return total ? static_cast<double>(differ) / static_cast<double>(total) : 0;
}

// Fraction of pixels that are not the grey background gradient: the
// coloured mesh is in the picture.
double coloured_fraction(const QImage& img)
{
    long n = 0, total = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            const QRgb p = img.pixel(x, y);
            n += std::abs(qRed(p) - qBlue(p)) > 30 || std::abs(qRed(p) - qGreen(p)) > 30;
            ++total;
        }
    return total ? static_cast<double>(n) / static_cast<double>(total) : 0;
}

double image_difference(const QImage& a, const QImage& b)
{
    if (a.size() != b.size() || a.isNull()) return 1;
    long n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) n += a.pixel(x, y) != b.pixel(x, y);
    return static_cast<double>(n) / (static_cast<double>(a.width()) * a.height());
}

// Closes the modal widgets that appear while it lives: every message box
// (its title and text recorded), and any other dialog after `handle` has
// had it (rejected if `handle` left it open, so a failing check cannot
// hang the test).
class ModalWatcher : public QObject {
public:
    explicit ModalWatcher(std::function<void(QWidget*)> handle = {}) : handle_(std::move(handle))
    {
        connect(&timer_, &QTimer::timeout, this, [this] { poll(); });
        timer_.start(20);
    }
    QStringList titles, texts;
    int dialogs = 0;

private:
    void poll()
    {
        QWidget* w = QApplication::activeModalWidget();
        if (!w || busy_ || !w->isVisible()) return;
        busy_ = true;
        if (auto* box = qobject_cast<QMessageBox*>(w)) {
            titles << box->windowTitle();
            texts << box->text();
            box->done(QMessageBox::Ok);
        } else {
            ++dialogs;
            if (handle_) handle_(w);
            if (auto* d = qobject_cast<QDialog*>(w); d && d->isVisible()) d->reject();
        }
        busy_ = false;
    }
    std::function<void(QWidget*)> handle_;
    QTimer timer_;
    bool busy_ = false;
};

void write_file(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(bytes), bytes.size());
}

// A tetrahedron: 4 vertices, 4 counter-clockwise faces.
const QByteArray kTetrahedron = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
// The third vertex has two coordinates.
const QByteArray kMalformed = "v 0 0 0\nv 1 0 0\nv 1 1\nf 1 2 3\n";

}  // namespace

class GuiTest : public QObject {
    Q_OBJECT
public:
    static void initMain()
    {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir()->path());
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir()->path());
        QCoreApplication::setOrganizationName("libquat-tests");
        QCoreApplication::setApplicationName("viewer_test_gui");
        QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    }

private:
    std::unique_ptr<MainWindow> window_;
    std::unique_ptr<QTemporaryDir> scratch_;

    template <typename T>
    T* find(const QString& name)
    {
        T* w = window_->findChild<T*>(name);
        if (!w) qWarning("no child %s", qPrintable(name));
        return w;
    }
    QString path(const QString& name) const { return QDir(scratch_->path()).filePath(name); }
    QImage grab_views()
    {
        auto* views = find<QVTKOpenGLNativeWidget>("scene_views");
        return views ? views->grabFramebuffer() : QImage();
    }
    // Pauses and shows time t through the slider, as a user scrubbing.
    void scrub_to_fraction(int slider_value)
    {
        auto* slider = find<QSlider>("timeline");
        QVERIFY(slider);
        slider->setValue(slider_value);
    }
    void trigger(const QString& action_name)
    {
        auto* a = window_->findChild<QAction*>(action_name);
        QVERIFY2(a, qPrintable(action_name));
        a->trigger();
    }

private slots:
    void initTestCase()
    {
        QVERIFY(settings_dir()->isValid());
        // As main.cpp: number parsing expects the C locale's decimal point.
        std::setlocale(LC_NUMERIC, "C");
    }

    void init()
    {
        QSettings().clear();
        scratch_ = std::make_unique<QTemporaryDir>();
        QVERIFY(scratch_->isValid());
        // Built the way main.cpp builds it: default options, first preset.
        Options options;
        SceneModel model;
        QCOMPARE(QString::fromStdString(build_scene(options, model)), QString());
        window_ = std::make_unique<MainWindow>(std::move(model), options);
        window_->resize(1400, 900);
        // Even width: the two viewports get the same number of pixels.
        find<QVTKOpenGLNativeWidget>("scene_views")->setFixedSize(800, 400);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        // Xvfb has no window manager to give the window focus; Qt's own
        // notion of the active window is what keyboard shortcuts need.
        QApplication::setActiveWindow(window_.get());
        QTRY_VERIFY_WITH_TIMEOUT(QApplication::activeWindow() == window_.get(), kWaitMs);
    }

    void cleanup()
    {
        window_.reset();
        scratch_.reset();
    }

    void docks_exist_and_show_the_scene()
    {
        for (const char* name : {"readouts", "keyframes", "plots", "gimbal"}) {
            auto* dock = find<QDockWidget>(name);
            QVERIFY2(dock, name);
            QVERIFY2(dock->toggleViewAction()->isChecked(), name);
        }
        QVERIFY(find<Readouts>("readouts_panel"));
        QVERIFY(find<KeyframeEditor>("keyframe_editor"));
        QVERIFY(find<QWidget>("plots_panel"));
        QVERIFY(find<QWidget>("gimbal_panel"));
        QCOMPARE(window_->model().schemes.size(), std::size_t{2});
        QVERIFY(find<QLabel>("readout_view_0"));
        QVERIFY(find<QLabel>("readout_view_1"));
        QVERIFY(!window_->findChild<QLabel*>("readout_view_2"));
        QCOMPARE(find<QListWidget>("key_list")->count(), 4);
        QCOMPARE(window_->strip().view_count(), std::size_t{2});
        const QImage img = grab_views();
        QCOMPARE(img.width(), 800 * window_->devicePixelRatio());
        QCOMPARE(img.height(), 400 * window_->devicePixelRatio());
        QVERIFY2(coloured_fraction(img) > 0.02, "the coloured book should be in the views");
    }

    void docks_update_with_the_time()
    {
        trigger("action_play_pause");  // the window starts playing
        QVERIFY(!window_->clock().playing());
        scrub_to_fraction(0);
        auto* readout = find<QLabel>("readout_view_1");
        const QString text0 = readout->text();
        auto* gimbal = window_->findChild<QWidget*>("gimbal_panel")->findChild<QVTKOpenGLNativeWidget*>();
        auto* plots = window_->findChild<QWidget*>("plots_panel")->findChild<QVTKOpenGLNativeWidget*>();
        QVERIFY(gimbal && plots);
        const QImage gimbal0 = gimbal->grabFramebuffer(), plots0 = plots->grabFramebuffer();
        scrub_to_fraction(500);
        QVERIFY(readout->text() != text0);
        // The gimbal's rings turn and the plots' cursor moves.
        QVERIFY(image_difference(gimbal0, gimbal->grabFramebuffer()) > 0.005);
        QVERIFY(image_difference(plots0, plots->grabFramebuffer()) > 0.0005);
    }

    void play_pause_and_step_with_the_keyboard()
    {
        QVERIFY(window_->clock().playing());  // no --time: the window plays
        QTest::keyClick(window_.get(), Qt::Key_Space);
        QVERIFY(!window_->clock().playing());
        QCOMPARE(find<QPushButton>("play")->text(), QString("Play"));
        const double t0 = window_->clock().time();
        QTest::qWait(150);
        QCOMPARE(window_->clock().time(), t0);  // paused: the time stays

        QTest::keyClick(window_.get(), Qt::Key_Space);
        QVERIFY(window_->clock().playing());
        QCOMPARE(find<QPushButton>("play")->text(), QString("Pause"));
        QTRY_VERIFY_WITH_TIMEOUT(window_->clock().time() != t0, kWaitMs);

        // The play button pauses too.
        QTest::mouseClick(find<QPushButton>("play"), Qt::LeftButton);
        QVERIFY(!window_->clock().playing());

        // Steps are 1/30 s and pause.
        scrub_to_fraction(500);
        QCOMPARE(window_->clock().time(), 2.25);
        QTest::keyClick(window_.get(), Qt::Key_Right);
        QVERIFY(std::fabs(window_->clock().time() - (2.25 + 1.0 / 30)) < 1e-12);
        QTest::keyClick(window_.get(), Qt::Key_Left);
        QTest::keyClick(window_.get(), Qt::Key_Left);
        QVERIFY(std::fabs(window_->clock().time() - (2.25 - 1.0 / 30)) < 1e-12);
        QVERIFY(find<QLabel>("time_label")->text().startsWith("2.217 / 4.500"));
        // At the start a step back stays at the start.
        scrub_to_fraction(0);
        QTest::keyClick(window_.get(), Qt::Key_Left);
        QCOMPARE(window_->clock().time(), 0.0);
    }

    void scrubbing_sets_the_time_and_the_readouts_follow_libquat()
    {
        auto* slider = find<QSlider>("timeline");
        QVERIFY(window_->clock().playing());
        // Halfway between key 1 (1.5 s) and key 2 (3 s).
        slider->setValue(500);
        QVERIFY(!window_->clock().playing());  // scrubbing pauses
        QCOMPARE(window_->clock().time(), 2.25);
        const auto& keys = window_->model().track.keys;
        QCOMPARE(keys.size(), std::size_t{4});
        const lq_quatd expect_a = half_way(keys[1].q, keys[2].q);
        // Euler lerp: halfway between the keys' authored xyz triples.
        const double mid[3] = {90 * kDeg, 72.5 * kDeg, 112.5 * kDeg};
        const lq_quatd expect_b = lq_quatd_from_euler(mid, LQ_EULER_EXTRINSIC_XYZ);
        QVERIFY2(same_rotation(window_->strip().view(0).orientation(), expect_a, 1e-12),
                 qPrintable(describe(window_->strip().view(0).orientation()) + " vs " + describe(expect_a)));
        QVERIFY2(same_rotation(window_->strip().view(1).orientation(), expect_b, 1e-12),
                 qPrintable(describe(window_->strip().view(1).orientation()) + " vs " + describe(expect_b)));
        QVERIFY(!same_rotation(expect_a, expect_b, 1e-4));  // the schemes really differ here
        lq_quatd shown;
        QVERIFY(readout_quat(find<QLabel>("readout_view_0")->text(), shown));
        QVERIFY2(same_rotation(shown, expect_a, 1e-9) || std::fabs(shown.w - expect_a.w) < 1e-5,
                 qPrintable(find<QLabel>("readout_view_0")->text()));
        for (double c : {shown.w - expect_a.w, shown.x - expect_a.x, shown.y - expect_a.y, shown.z - expect_a.z})
            QVERIFY(std::fabs(c) <= 6e-6);
        QVERIFY(readout_quat(find<QLabel>("readout_view_1")->text(), shown));
        for (double c : {shown.w - expect_b.w, shown.x - expect_b.x, shown.y - expect_b.y, shown.z - expect_b.z})
            QVERIFY(std::fabs(c) <= 6e-6);
        QVERIFY(find<QLabel>("time_label")->text().startsWith("2.250 / 4.500"));

        // The keyboard on the slider scrubs too (page step of 10 of 1000).
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_PageUp);
        QVERIFY(std::fabs(window_->clock().time() - 4.5 * 510 / 1000) < 1e-12);
        // At t = 0 both views show key 0, the identity.
        slider->setValue(0);
        QVERIFY(same_rotation(window_->strip().view(0).orientation(), {1, 0, 0, 0}, 1e-15));
        QVERIFY(same_rotation(window_->strip().view(1).orientation(), {1, 0, 0, 0}, 1e-15));
    }

    void a_scheme_change_changes_the_view()
    {
        scrub_to_fraction(166);  // t = 0.747 s, between key 0 and key 1
        const double t = window_->clock().time();
        QVERIFY(std::fabs(t - 0.747) < 1e-12);
        const QImage before = grab_views();
        QVERIFY2(left_right_difference(before) > 0.02, "SLERP and Euler lerp differ between keys");
        auto* combo = find<QComboBox>("scheme_view_1");
        QVERIFY(combo);
        QCOMPARE(combo->currentText(), QString::fromStdString(lqapp::scheme_label(window_->model().schemes[1])));
        combo->setCurrentIndex(scheme_index({lqapp::Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ}));
        QVERIFY(window_->model().schemes[1].scheme == lqapp::Scheme::Slerp);
        const lq_quatd expect = lqapp::sample(window_->model().track, {lqapp::Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ}, t);
        QVERIFY(same_rotation(window_->strip().view(1).orientation(), expect, 1e-12));
        QVERIFY(same_rotation(window_->strip().view(0).orientation(), expect, 1e-12));
        const QImage after = grab_views();
        QVERIFY2(left_right_difference(after) < 0.002, "two SLERP views show the same picture");
        // Squad: a third, different orientation at this time.
        combo->setCurrentIndex(scheme_index({lqapp::Scheme::Squad, LQ_EULER_EXTRINSIC_XYZ}));
        QVERIFY(window_->model().schemes[1].scheme == lqapp::Scheme::Squad);
        QVERIFY(same_rotation(window_->strip().view(1).orientation(),
                              lqapp::sample(window_->model().track, window_->model().schemes[1], t), 1e-15));
        QVERIFY(!same_rotation(window_->strip().view(1).orientation(), expect, 1e-9));
    }

    void editing_euler_angles_updates_the_other_forms()
    {
        trigger("action_play_pause");
        auto* list = find<QListWidget>("key_list");
        list->setCurrentRow(0);
        QCOMPARE(find<QComboBox>("key_convention")->currentText(), QString("XYZ"));
        auto* e0 = find<QDoubleSpinBox>("key_euler_0");
        auto* e1 = find<QDoubleSpinBox>("key_euler_1");
        // Typed, as a user would: select, type, Enter.
        e0->setFocus();
        e0->selectAll();
        QTest::keyClicks(e0, "90");
        QTest::keyClick(e0, Qt::Key_Return);
        // 90° about x: (cos 45°, sin 45°, 0, 0), axis x, angle 90°.
        const double h = std::sqrt(0.5);
        const double want_q1[4] = {h, h, 0, 0};
        for (int i = 0; i < 4; ++i)
            QVERIFY2(std::fabs(find<QDoubleSpinBox>(QString("key_quat_%1").arg(i))->value() - want_q1[i]) < 1e-6,
                     qPrintable(QString::number(i)));
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_axis_0")->value() - 1) < 1e-4);
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_angle")->value() - 90) < 1e-3);
        QVERIFY(same_rotation(window_->model().track.keys[0].q, {h, h, 0, 0}, 1e-12));

        // Intrinsic XYZ (90°, 90°, 0) = Rx(90°)·Ry(90°): q = (½, ½, ½, ½),
        // 120° about (1, 1, 1)/√3 — by hand, and as libquat converts.
        e1->setValue(90);
        const double want_q2[4] = {0.5, 0.5, 0.5, 0.5};
        const double angles[3] = {kPi / 2, kPi / 2, 0};
        const lq_quatd lib = lq_quatd_from_euler(angles, LQ_EULER_INTRINSIC_XYZ);
        lq_vec3d lib_axis;
        double lib_angle = 0;
        lq_quatd_to_axis_angle(lib, &lib_axis, &lib_angle);
        const double lib_q[4] = {lib.w, lib.x, lib.y, lib.z};
        for (int i = 0; i < 4; ++i) {
            const double shown = find<QDoubleSpinBox>(QString("key_quat_%1").arg(i))->value();
            QVERIFY(std::fabs(shown - want_q2[i]) < 1e-6);
            QVERIFY(std::fabs(shown - lib_q[i]) < 1e-6);
        }
        const double r3 = 1 / std::sqrt(3.0);
        const double lib_axis_c[3] = {lib_axis.x, lib_axis.y, lib_axis.z};
        for (int i = 0; i < 3; ++i) {
            const double shown = find<QDoubleSpinBox>(QString("key_axis_%1").arg(i))->value();
            QVERIFY(std::fabs(shown - r3) < 1e-4);
            QVERIFY(std::fabs(shown - lib_axis_c[i]) < 1e-4);
        }
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_angle")->value() - 120) < 1e-3);
        QVERIFY(std::fabs(lib_angle - 120 * kDeg) < 1e-12);
        const lqapp::Key& k0 = window_->model().track.keys[0];
        QVERIFY(k0.has_euler && k0.euler_convention == LQ_EULER_INTRINSIC_XYZ);
        QVERIFY(same_rotation(k0.q, {0.5, 0.5, 0.5, 0.5}, 1e-12));
        // The view shows the edited key at its time.
        scrub_to_fraction(0);
        QVERIFY(same_rotation(window_->strip().view(0).orientation(), {0.5, 0.5, 0.5, 0.5}, 1e-12));

        // Axis–angle: 90° about z → quaternion (cos 45°, 0, 0, sin 45°),
        // Euler XYZ (0, 0, 90°).
        find<QDoubleSpinBox>("key_axis_0")->setValue(0);
        find<QDoubleSpinBox>("key_axis_1")->setValue(0);
        find<QDoubleSpinBox>("key_axis_2")->setValue(1);
        find<QDoubleSpinBox>("key_angle")->setValue(90);
        QVERIFY(same_rotation(window_->model().track.keys[0].q, {h, 0, 0, h}, 1e-9));
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_quat_0")->value() - h) < 1e-6);
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_quat_3")->value() - h) < 1e-6);
        QVERIFY(std::fabs(e0->value()) < 1e-3 && std::fabs(e1->value()) < 1e-3);
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_euler_2")->value() - 90) < 1e-3);

        // Quaternion: x typed equal to w, so (h, h, 0, h), normalised to
        // (1, 1, 0, 1)/√3: 2·acos(1/√3) ≈ 109.47° about (1, 0, 1)/√2.
        find<QDoubleSpinBox>("key_quat_1")->setValue(find<QDoubleSpinBox>("key_quat_0")->value());
        const lq_quatd q3 = window_->model().track.keys[0].q;
        QVERIFY2(same_rotation(q3, {r3, r3, 0, r3}, 1e-6), qPrintable(describe(q3)));
        QVERIFY(std::fabs(find<QDoubleSpinBox>("key_angle")->value() - 2 * std::acos(r3) / kDeg) < 1e-2);

        // Degenerate forms are refused with a message; the key keeps its value.
        find<QDoubleSpinBox>("key_axis_0")->setValue(0);
        find<QDoubleSpinBox>("key_axis_1")->setValue(0);
        const lq_quatd before_zero = window_->model().track.keys[0].q;
        find<QDoubleSpinBox>("key_axis_2")->setValue(0);
        QVERIFY(find<QLabel>("key_message")->text().contains("zero vector"));
        QVERIFY(same_rotation(window_->model().track.keys[0].q, before_zero, 1e-15));
        // A key time outside its neighbours is refused too.
        list->setCurrentRow(1);
        find<QDoubleSpinBox>("key_time")->setValue(3.5);
        QVERIFY(find<QLabel>("key_message")->text().contains("earlier than the next key"));
        QCOMPARE(window_->model().track.keys[1].time, 1.5);
    }

    void keys_are_added_removed_and_reordered()
    {
        trigger("action_play_pause");
        auto* list = find<QListWidget>("key_list");
        const auto keys0 = window_->model().track.keys;
        list->setCurrentRow(0);
        QTest::mouseClick(find<QPushButton>("key_add"), Qt::LeftButton);
        const auto& keys = window_->model().track.keys;
        QCOMPARE(keys.size(), std::size_t{5});
        QCOMPARE(list->count(), 5);
        QCOMPARE(list->currentRow(), 1);
        QCOMPARE(keys[1].time, 0.75);  // halfway between 0 and 1.5 s
        QVERIFY(same_rotation(keys[1].q, half_way(keys0[0].q, keys0[1].q), 1e-12));
        QCOMPARE(window_->clock().end(), kEnd);
        // Adding after the last key extends the track by a second.
        list->setCurrentRow(4);
        QTest::mouseClick(find<QPushButton>("key_add"), Qt::LeftButton);
        QCOMPARE(window_->model().track.keys.size(), std::size_t{6});
        QCOMPARE(window_->model().track.keys.back().time, kEnd + 1);
        QCOMPARE(window_->clock().end(), kEnd + 1);

        // Remove the two added keys: the original track.
        QTest::mouseClick(find<QPushButton>("key_remove"), Qt::LeftButton);
        list->setCurrentRow(1);
        QTest::mouseClick(find<QPushButton>("key_remove"), Qt::LeftButton);
        QCOMPARE(window_->model().track.keys.size(), std::size_t{4});
        for (std::size_t i = 0; i < 4; ++i) {
            QCOMPARE(window_->model().track.keys[i].time, keys0[i].time);
            QVERIFY(same_rotation(window_->model().track.keys[i].q, keys0[i].q, 1e-15));
        }

        // Down swaps the orientations of keys 1 and 2; times stay in order.
        list->setCurrentRow(1);
        QTest::mouseClick(find<QPushButton>("key_down"), Qt::LeftButton);
        QCOMPARE(list->currentRow(), 2);
        QVERIFY(same_rotation(window_->model().track.keys[1].q, keys0[2].q, 1e-15));
        QVERIFY(same_rotation(window_->model().track.keys[2].q, keys0[1].q, 1e-15));
        QCOMPARE(window_->model().track.keys[1].time, 1.5);
        QCOMPARE(window_->model().track.keys[2].time, 3.0);
        QTest::mouseClick(find<QPushButton>("key_up"), Qt::LeftButton);
        QVERIFY(same_rotation(window_->model().track.keys[1].q, keys0[1].q, 1e-15));
        // The first key cannot move up.
        list->setCurrentRow(0);
        QTest::mouseClick(find<QPushButton>("key_up"), Qt::LeftButton);
        QVERIFY(find<QLabel>("key_message")->text().contains("already at that end"));

        // Down to two keys; the third removal is refused.
        QTest::mouseClick(find<QPushButton>("key_remove"), Qt::LeftButton);
        QTest::mouseClick(find<QPushButton>("key_remove"), Qt::LeftButton);
        QCOMPARE(window_->model().track.keys.size(), std::size_t{2});
        QTest::mouseClick(find<QPushButton>("key_remove"), Qt::LeftButton);
        QCOMPARE(window_->model().track.keys.size(), std::size_t{2});
        QVERIFY(find<QLabel>("key_message")->text().contains("at least two keys"));
    }

    void a_malformed_mesh_shows_a_dialog_and_keeps_the_scene()
    {
        trigger("action_play_pause");
        const QString bad = path("bad.obj");
        write_file(bad, kMalformed);
        const std::size_t vertices = window_->model().mesh.vertex_count();
        bool ok = true;
        {
            ModalWatcher watcher;
            ok = window_->open_mesh(bad);
            QCOMPARE(watcher.texts.size(), 1);
            QCOMPARE(watcher.titles.front(), QString("Cannot open mesh"));
            QVERIFY2(watcher.texts.front().contains("bad.obj"), qPrintable(watcher.texts.front()));
            QVERIFY2(watcher.texts.front().contains("not a finite number"), qPrintable(watcher.texts.front()));
        }
        QVERIFY(!ok);
        // A missing file is named too.
        {
            ModalWatcher watcher;
            QVERIFY(!window_->open_mesh(path("missing.obj")));
            QCOMPARE(watcher.texts.size(), 1);
            QVERIFY2(watcher.texts.front().contains("missing.obj"), qPrintable(watcher.texts.front()));
        }
        QCOMPARE(window_->model().mesh_source, std::string("book"));
        QCOMPARE(window_->model().mesh.vertex_count(), vertices);
        QVERIFY(QSettings().value("recent").toStringList().isEmpty());
        // The book still renders.
        scrub_to_fraction(0);
        QVERIFY(coloured_fraction(grab_views()) > 0.02);
    }

    void dropping_a_mesh_file_opens_it()
    {
        const QString good = path("tetra.obj");
        const QString bad = path("broken.obj");
        write_file(good, kTetrahedron);
        write_file(bad, kMalformed);
        auto drop = [this](const QString& file) {
            QMimeData mime;
            mime.setUrls({QUrl::fromLocalFile(file)});
            QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(window_.get(), &enter);
            QDropEvent event(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(window_.get(), &event);
            return enter.isAccepted();
        };
        trigger("action_play_pause");
        scrub_to_fraction(0);
        const QImage book_image = grab_views();
        {
            ModalWatcher watcher;
            QVERIFY(drop(good));
            QVERIFY2(watcher.texts.isEmpty(), qPrintable(watcher.texts.join("\n")));
        }
        QCOMPARE(QString::fromStdString(window_->model().mesh_source), good);
        QCOMPARE(window_->model().mesh.triangle_count(), std::size_t{4});
        QCOMPARE(window_->model().mesh.vertex_count(), std::size_t{4});
        QVERIFY(window_->windowTitle().endsWith("tetra.obj"));
        // The recent files list and menu have it.
        const QString abs = QFileInfo(good).absoluteFilePath();
        QCOMPARE(QSettings().value("recent").toStringList(), QStringList{abs});
        auto* recent = find<QMenu>("recent_menu");
        QVERIFY(recent && recent->isEnabled());
        QCOMPARE(recent->actions().size(), 1);
        QCOMPARE(recent->actions().front()->text(), abs);
        // The views show the tetrahedron now, not the book.
        const QImage tetra_image = grab_views();
        QVERIFY(image_difference(book_image, tetra_image) > 0.02);

        {
            ModalWatcher watcher;
            drop(bad);
            QCOMPARE(watcher.texts.size(), 1);
            QVERIFY(watcher.texts.front().contains("broken.obj"));
        }
        QCOMPARE(QString::fromStdString(window_->model().mesh_source), good);
        QVERIFY(window_->open_mesh("book"));
        QCOMPARE(QSettings().value("recent").toStringList(), QStringList{abs});  // built-ins are not files
        // The recent entry reopens the file.
        recent->actions().front()->trigger();
        QCOMPARE(QString::fromStdString(window_->model().mesh_source), abs);
    }

    void a_saved_scene_loads_back()
    {
        trigger("action_play_pause");
        // Change keys, schemes and camera from the preset's.
        find<QComboBox>("scheme_view_0")->setCurrentIndex(scheme_index({lqapp::Scheme::Squad, LQ_EULER_EXTRINSIC_XYZ}));
        find<QComboBox>("scheme_view_1")->setCurrentIndex(
            scheme_index({lqapp::Scheme::EulerLerp, LQ_EULER_INTRINSIC_ZYX}));
        find<QListWidget>("key_list")->setCurrentRow(2);
        find<QDoubleSpinBox>("key_euler_2")->setValue(33);
        window_->strip().camera()->Azimuth(40);
        window_->strip().camera()->Elevation(15);
        window_->strip().camera()->OrthogonalizeViewUp();  // as the interactor does
        const SceneModel saved = window_->model();
        const CameraPose pose = window_->strip().camera_pose();

        const QString file = path("scene.json");
        QCOMPARE(QString::fromStdString(window_->save_scene(file)), QString());
        QVERIFY(QFileInfo(file).size() > 0);
        // Something else, then the file again.
        QVERIFY(window_->open_mesh("gimbal"));
        window_->strip().camera()->Azimuth(-70);
        QVERIFY(window_->open_scene(file));
        const SceneModel& m = window_->model();
        QCOMPARE(m.mesh_source, saved.mesh_source);
        QCOMPARE(m.schemes.size(), saved.schemes.size());
        for (std::size_t i = 0; i < m.schemes.size(); ++i) {
            QVERIFY(m.schemes[i].scheme == saved.schemes[i].scheme);
            if (m.schemes[i].scheme == lqapp::Scheme::EulerLerp) QCOMPARE(m.schemes[i].convention, saved.schemes[i].convention);
        }
        QCOMPARE(m.schemes[1].convention, LQ_EULER_INTRINSIC_ZYX);
        QCOMPARE(m.track.keys.size(), saved.track.keys.size());
        for (std::size_t i = 0; i < m.track.keys.size(); ++i) {
            QCOMPARE(m.track.keys[i].time, saved.track.keys[i].time);
            QVERIFY(same_rotation(m.track.keys[i].q, saved.track.keys[i].q, 1e-12));
            QCOMPARE(m.track.keys[i].has_euler, saved.track.keys[i].has_euler);
        }
        QVERIFY(std::fabs(m.track.keys[2].euler[2] - 33 * kDeg) < 1e-12);
        const CameraPose back = window_->strip().camera_pose();
        for (int i = 0; i < 3; ++i) {
            QVERIFY(std::fabs(back.position[i] - pose.position[i]) < 1e-9);
            QVERIFY(std::fabs(back.focal_point[i] - pose.focal_point[i]) < 1e-9);
            QVERIFY(std::fabs(back.view_up[i] - pose.view_up[i]) < 1e-9);
        }
        QCOMPARE(back.view_angle_deg, pose.view_angle_deg);
        QCOMPARE(find<QComboBox>("scheme_view_1")->currentIndex(),
                 scheme_index({lqapp::Scheme::EulerLerp, LQ_EULER_INTRINSIC_ZYX}));
        QCOMPARE(QSettings().value("recent").toStringList().front(), QFileInfo(file).absoluteFilePath());

        // Degenerate: a folder that does not exist is a reason, not a crash;
        // a malformed scene file is a dialog and the scene stays.
        QVERIFY(!window_->save_scene(path("no/such/folder/scene.json")).empty());
        write_file(path("bad.json"), "{\"mesh\": \"book\", \"keys\": 3}");
        {
            ModalWatcher watcher;
            QVERIFY(!window_->open_scene(path("bad.json")));
            QCOMPARE(watcher.texts.size(), 1);
            QCOMPARE(watcher.titles.front(), QString("Cannot open scene"));
        }
        QCOMPARE(window_->model().schemes[1].convention, LQ_EULER_INTRINSIC_ZYX);
    }

    void the_export_dialog_validates_and_writes_the_frames()
    {
        const QString frames = path("frames");
        QString first_error;
        auto watcher = std::make_unique<ModalWatcher>([&](QWidget* w) {
            auto* d = qobject_cast<ExportOptionsDialog*>(w);
            QVERIFY(d);
            auto* fps = d->findChild<QLineEdit*>("export_fps");
            auto* whole = d->findChild<QCheckBox*>("export_whole_track");
            auto* duration = d->findChild<QLineEdit*>("export_duration");
            auto* size = d->findChild<QLineEdit*>("export_size");
            auto* output = d->findChild<QLineEdit*>("export_output");
            auto* error = d->findChild<QLabel*>("export_error");
            QVERIFY(fps && whole && duration && size && output && error);
            QVERIFY(whole->isChecked());
            QVERIFY(!duration->isEnabled());
            fps->setText("0");  // out of range: refused, the dialog stays
            size->setText("160x120");
            output->setText(frames);
            d->accept();
            QVERIFY(d->isVisible());
            first_error = error->text();
            fps->setText("4");
            size->setText("12x9000");  // each side from 64 to 8192
            d->accept();
            QVERIFY(d->isVisible());
            QVERIFY(error->text().startsWith("Size"));
            size->setText("160x120");
            whole->setChecked(false);
            QVERIFY(duration->isEnabled());
            duration->setText("-1");
            d->accept();
            QVERIFY(error->text().startsWith("Duration"));
            duration->setText("1");
            d->accept();
            QVERIFY(!d->isVisible());
        });
        trigger("action_export_frames");
        QCOMPARE(watcher->dialogs, 1);
        QVERIFY2(first_error.startsWith("Frames per second"), qPrintable(first_error));
        QVERIFY2(watcher->texts.isEmpty(), qPrintable(watcher->texts.join("\n")));
        watcher.reset();
        // 1 s at 4 fps: t = 0, 0.25, ..., 1 → floor(1 · 4) + 1 = 5 frames.
        const QStringList files = QDir(frames).entryList({"*.png"}, QDir::Files, QDir::Name);
        QCOMPARE(files, (QStringList{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png",
                                     "frame_0004.png"}));
        const QImage img(QDir(frames).filePath("frame_0004.png"));
        QCOMPARE(img.size(), QSize(160, 120));
        QVERIFY(coloured_fraction(img) > 0.02);
        // Remembered, and offered again next time.
        QSettings s;
        QCOMPARE(s.value("export/fps").toDouble(), 4.0);
        QCOMPARE(s.value("export/size").toString(), QString("160x120"));
        QCOMPARE(s.value("export/whole_track").toBool(), false);
        QString offered_fps, offered_size, offered_output;
        ModalWatcher again([&](QWidget* w) {
            auto* d = qobject_cast<ExportOptionsDialog*>(w);
            QVERIFY(d);
            offered_fps = d->findChild<QLineEdit*>("export_fps")->text();
            offered_size = d->findChild<QLineEdit*>("export_size")->text();
            offered_output = d->findChild<QLineEdit*>("export_output")->text();
            d->reject();
        });
        trigger("action_export_frames");
        QCOMPARE(again.dialogs, 1);
        QCOMPARE(offered_fps, QString("4"));
        QCOMPARE(offered_size, QString("160x120"));
        QCOMPARE(offered_output, frames);
    }

    void a_screenshot_is_the_current_frame_at_the_views_size()
    {
        trigger("action_play_pause");
        scrub_to_fraction(500);
        const QString png = path("shot.png");
        QCOMPARE(QString::fromStdString(window_->export_screenshot_file(png)), QString());
        const QImage img(png);
        QCOMPARE(img.size(), QSize(800, 400) * window_->devicePixelRatio());
        QVERIFY(coloured_fraction(img) > 0.02);
        QVERIFY2(left_right_difference(img) > 0.02, "t = 2.25 s: SLERP and Euler lerp differ");
        // A folder that does not exist is a reason naming it, not a crash.
        const std::string problem = window_->export_screenshot_file(path("no/such/shot.png"));
        QVERIFY2(problem.find("does not exist") != std::string::npos, problem.c_str());
    }

    void the_export_dialog_writes_a_video()
    {
        const QString video = path("clip.ogv");
        QString missing_folder_error;
        ModalWatcher watcher([&](QWidget* w) {
            auto* d = qobject_cast<ExportOptionsDialog*>(w);
            QVERIFY(d);
            d->findChild<QLineEdit*>("export_fps")->setText("5");
            d->findChild<QCheckBox*>("export_whole_track")->setChecked(false);
            d->findChild<QLineEdit*>("export_duration")->setText("1");
            d->findChild<QLineEdit*>("export_size")->setText("128x96");
            d->findChild<QLineEdit*>("export_output")->setText(path("no/such/clip.ogv"));
            d->accept();
            missing_folder_error = d->findChild<QLabel*>("export_error")->text();
            d->findChild<QLineEdit*>("export_output")->setText(video);
            d->accept();
        });
        trigger("action_export_video");
        QCOMPARE(watcher.dialogs, 1);
        QVERIFY2(missing_folder_error.contains("does not exist"), qPrintable(missing_folder_error));
        QVERIFY2(watcher.texts.isEmpty(), qPrintable(watcher.texts.join("\n")));
        QVERIFY(QFileInfo(video).size() > 0);
        QFile f(video);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.read(4), QByteArray("OggS"));
    }
};

QTEST_MAIN(GuiTest)
#include "test_gui.moc"
