#include "keyframe_editor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace quatviewer {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

QDoubleSpinBox* spin(double lo, double hi, int decimals, double step)
{
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setKeyboardTracking(false);
    return s;
}

}  // namespace

std::string add_key_after(lqapp::Track& track, std::size_t index)
{
    if (index >= track.keys.size()) return "no key selected";
    lqapp::Key key = track.keys[index];
    if (index + 1 == track.keys.size()) {
        key.time += 1.0;
    } else {
        const lqapp::Key& next = track.keys[index + 1];
        key.time = 0.5 * (track.keys[index].time + next.time);
        if (!(key.time > track.keys[index].time && key.time < next.time)) return "the keys are too close to add one between them";
        key.q = lq_quatd_slerp(track.keys[index].q, next.q, 0.5);
        key.has_euler = false;
    }
    track.keys.insert(track.keys.begin() + static_cast<std::ptrdiff_t>(index + 1), key);
    return "";
}

std::string remove_key(lqapp::Track& track, std::size_t index)
{
    if (index >= track.keys.size()) return "no key selected";
    if (track.keys.size() <= 2) return "a track needs at least two keys";
    track.keys.erase(track.keys.begin() + static_cast<std::ptrdiff_t>(index));
    return "";
}

std::string move_key(lqapp::Track& track, std::size_t index, int direction)
{
    if (index >= track.keys.size()) return "no key selected";
    const long long other = static_cast<long long>(index) + (direction < 0 ? -1 : 1);
    if (other < 0 || other >= static_cast<long long>(track.keys.size())) return "the key is already at that end";
    lqapp::Key& a = track.keys[index];
    lqapp::Key& b = track.keys[static_cast<std::size_t>(other)];
    std::swap(a, b);
    std::swap(a.time, b.time);
    return "";
}

std::string set_key_time(lqapp::Track& track, std::size_t index, double time)
{
    if (index >= track.keys.size()) return "no key selected";
    if (!std::isfinite(time)) return "the time must be a finite number";
    if (index > 0 && !(time > track.keys[index - 1].time)) return "the time must be later than the previous key's";
    if (index + 1 < track.keys.size() && !(time < track.keys[index + 1].time))
        return "the time must be earlier than the next key's";
    track.keys[index].time = time;
    return "";
}

KeyframeEditor::KeyframeEditor(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    list_ = new QListWidget;
    list_->setObjectName("key_list");
    list_->setMinimumHeight(90);
    layout->addWidget(list_);
    auto* buttons = new QHBoxLayout;
    add_ = new QPushButton("Add");
    remove_ = new QPushButton("Remove");
    up_ = new QPushButton("Up");
    down_ = new QPushButton("Down");
    add_->setObjectName("key_add");
    remove_->setObjectName("key_remove");
    up_->setObjectName("key_up");
    down_->setObjectName("key_down");
    for (QPushButton* b : {add_, remove_, up_, down_}) buttons->addWidget(b);
    layout->addLayout(buttons);

    auto* form = new QFormLayout;
    time_ = spin(-1e6, 1e6, 3, 0.1);
    time_->setObjectName("key_time");
    form->addRow("Time (s)", time_);
    convention_ = new QComboBox;
    convention_->setObjectName("key_convention");
    for (int c = 0; c < LQ_EULER_COUNT; ++c) convention_->addItem(lq_euler_name(static_cast<lq_euler>(c)));
    convention_->setCurrentIndex(LQ_EULER_INTRINSIC_XYZ);
    form->addRow("Euler convention", convention_);
    auto* euler_row = new QHBoxLayout;
    for (auto& s : euler_) {
        s = spin(-3600, 3600, 3, 5);
        s->setObjectName(QString("key_euler_%1").arg(&s - euler_.data()));
        s->setSuffix("°");
        euler_row->addWidget(s);
    }
    form->addRow("Euler angles", euler_row);
    auto* axis_row = new QHBoxLayout;
    for (auto& s : axis_) {
        s = spin(-1e3, 1e3, 4, 0.1);
        s->setObjectName(QString("key_axis_%1").arg(&s - axis_.data()));
        axis_row->addWidget(s);
    }
    angle_ = spin(-3600, 3600, 3, 5);
    angle_->setObjectName("key_angle");
    angle_->setSuffix("°");
    axis_row->addWidget(angle_);
    form->addRow("Axis, angle", axis_row);
    auto* quat_row = new QHBoxLayout;
    for (auto& s : quat_) {
        s = spin(-1e3, 1e3, 6, 0.05);
        s->setObjectName(QString("key_quat_%1").arg(&s - quat_.data()));
        quat_row->addWidget(s);
    }
    form->addRow("Quat w,x,y,z", quat_row);
    layout->addLayout(form);
    message_ = new QLabel;
    message_->setObjectName("key_message");
    message_->setWordWrap(true);
    layout->addWidget(message_);
    layout->addStretch(1);

    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) { show_key(row); });
    connect(add_, &QPushButton::clicked, this, [this] {
        const int i = current();
        const std::string p = add_key_after(track_, static_cast<std::size_t>(std::max(i, 0)));
        commit(p);
        if (p.empty()) refresh_list(i + 1);
    });
    connect(remove_, &QPushButton::clicked, this, [this] {
        const int i = current();
        const std::string p = remove_key(track_, static_cast<std::size_t>(std::max(i, 0)));
        commit(p);
        if (p.empty()) refresh_list(std::max(0, i - 1));
    });
    connect(up_, &QPushButton::clicked, this, [this] {
        const int i = current();
        const std::string p = move_key(track_, static_cast<std::size_t>(std::max(i, 0)), -1);
        commit(p);
        if (p.empty()) refresh_list(i - 1);
    });
    connect(down_, &QPushButton::clicked, this, [this] {
        const int i = current();
        const std::string p = move_key(track_, static_cast<std::size_t>(std::max(i, 0)), +1);
        commit(p);
        if (p.empty()) refresh_list(i + 1);
    });
    connect(time_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] { apply_time(); });
    connect(convention_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] { show_key(current()); });
    for (auto* s : euler_) connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] { apply_euler(); });
    for (auto* s : axis_) connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] { apply_axis_angle(); });
    connect(angle_, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] { apply_axis_angle(); });
    for (auto* s : quat_) connect(s, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] { apply_quat(); });
}

int KeyframeEditor::current() const
{
    return list_->currentRow();
}

void KeyframeEditor::set_track(const lqapp::Track& track)
{
    track_ = track;
    refresh_list(0);
}

void KeyframeEditor::refresh_list(int select)
{
    updating_ = true;
    list_->clear();
    for (std::size_t i = 0; i < track_.keys.size(); ++i) {
        const lqapp::Key& k = track_.keys[i];
        list_->addItem(QString::asprintf("%zu  t=%.3f s  q=(%.3f, %.3f, %.3f, %.3f)%s", i, k.time, k.q.w, k.q.x, k.q.y,
                                         k.q.z, k.has_euler ? "  [euler]" : ""));
    }
    updating_ = false;
    const int n = static_cast<int>(track_.keys.size());
    list_->setCurrentRow(std::clamp(select, 0, std::max(0, n - 1)));
    show_key(list_->currentRow());
}

void KeyframeEditor::show_key(int index)
{
    if (updating_ || index < 0 || static_cast<std::size_t>(index) >= track_.keys.size()) return;
    updating_ = true;
    const lqapp::Key& k = track_.keys[static_cast<std::size_t>(index)];
    time_->setValue(k.time);
    const auto conv = static_cast<lq_euler>(convention_->currentIndex());
    double e[3] = {0, 0, 0};
    if (k.has_euler && k.euler_convention == conv) {
        for (int i = 0; i < 3; ++i) e[i] = k.euler[i];
    } else {
        lq_quatd_to_euler(k.q, conv, e, nullptr);
    }
    for (int i = 0; i < 3; ++i) euler_[i]->setValue(e[i] * kDeg);
    lq_vec3d axis;
    double angle = 0;
    lq_quatd_to_axis_angle(k.q, &axis, &angle);
    axis_[0]->setValue(axis.x);
    axis_[1]->setValue(axis.y);
    axis_[2]->setValue(axis.z);
    angle_->setValue(angle * kDeg);
    const double q[4] = {k.q.w, k.q.x, k.q.y, k.q.z};
    for (int i = 0; i < 4; ++i) quat_[i]->setValue(q[i]);
    updating_ = false;
}

void KeyframeEditor::commit(const std::string& problem)
{
    message_->setText(QString::fromStdString(problem));
    if (problem.empty()) emit track_edited(track_);
}

void KeyframeEditor::apply_time()
{
    if (updating_ || current() < 0) return;
    const std::string p = set_key_time(track_, static_cast<std::size_t>(current()), time_->value());
    commit(p);
    refresh_list(current());
}

void KeyframeEditor::apply_euler()
{
    if (updating_ || current() < 0) return;
    lqapp::Key& k = track_.keys[static_cast<std::size_t>(current())];
    k.euler_convention = static_cast<lq_euler>(convention_->currentIndex());
    for (int i = 0; i < 3; ++i) k.euler[static_cast<std::size_t>(i)] = euler_[i]->value() / kDeg;
    k.has_euler = true;
    k.q = lq_quatd_from_euler(k.euler.data(), k.euler_convention);
    commit("");
    refresh_list(current());
}

void KeyframeEditor::apply_axis_angle()
{
    if (updating_ || current() < 0) return;
    const lq_vec3d axis{axis_[0]->value(), axis_[1]->value(), axis_[2]->value()};
    lq_quatd q;
    if (lq_quatd_from_axis_angle_checked(axis, angle_->value() / kDeg, &q) != LQ_OK) {
        commit("the axis must not be the zero vector");
        return;
    }
    lqapp::Key& k = track_.keys[static_cast<std::size_t>(current())];
    k.q = q;
    k.has_euler = false;
    commit("");
    refresh_list(current());
}

void KeyframeEditor::apply_quat()
{
    if (updating_ || current() < 0) return;
    const lq_quatd raw{quat_[0]->value(), quat_[1]->value(), quat_[2]->value(), quat_[3]->value()};
    lq_quatd q;
    if (lq_quatd_normalize_checked(raw, &q) != LQ_OK) {
        commit("the zero quaternion is not a rotation");
        return;
    }
    lqapp::Key& k = track_.keys[static_cast<std::size_t>(current())];
    k.q = q;
    k.has_euler = false;
    commit("");
    refresh_list(current());
}

}  // namespace quatviewer
