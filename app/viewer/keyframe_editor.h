// Editing the keyframe track: a list of keys (add, remove, move up/down)
// and the selected key's time and orientation, typed as Euler angles (in a
// chosen convention), axis–angle or a quaternion; editing one form updates
// the other two at once. An edit that would make the track unusable (time
// not between its neighbours, zero axis or quaternion) is refused with a
// message and the key keeps its last valid value.
// Object names: key_list, key_add, key_remove, key_up, key_down, key_time,
// key_convention, key_euler_<0..2>, key_axis_<0..2>, key_angle,
// key_quat_<0..3> (w, x, y, z), key_message.
#pragma once

#include "common/keyframes.h"

#include <QWidget>

#include <array>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace quatviewer {

// The pure operations behind the buttons (unit tested). Each returns "" and
// changes `track` on success, or a reason and leaves it unchanged.
// Adds a key after `index` (at the end: one second later, same
// orientation; else halfway in time, orientation by SLERP).
std::string add_key_after(lqapp::Track& track, std::size_t index);
// Needs at least 3 keys (a track has at least 2).
std::string remove_key(lqapp::Track& track, std::size_t index);
// Swaps the orientations of keys index and index±1; times stay in order.
std::string move_key(lqapp::Track& track, std::size_t index, int direction);
// Sets the time of a key, strictly between its neighbours.
std::string set_key_time(lqapp::Track& track, std::size_t index, double time);

class KeyframeEditor : public QWidget {
    Q_OBJECT
public:
    explicit KeyframeEditor(QWidget* parent = nullptr);
    void set_track(const lqapp::Track& track);
    const lqapp::Track& track() const { return track_; }

signals:
    void track_edited(const lqapp::Track& track);

private:
    void refresh_list(int select);
    void show_key(int index);
    void apply_euler();
    void apply_axis_angle();
    void apply_quat();
    void apply_time();
    void commit(const std::string& problem);
    int current() const;

    lqapp::Track track_;
    bool updating_ = false;
    QListWidget* list_;
    QPushButton *add_, *remove_, *up_, *down_;
    QDoubleSpinBox* time_;
    QComboBox* convention_;
    std::array<QDoubleSpinBox*, 3> euler_{};
    std::array<QDoubleSpinBox*, 3> axis_{};
    QDoubleSpinBox* angle_;
    std::array<QDoubleSpinBox*, 4> quat_{};
    QLabel* message_;
};

}  // namespace quatviewer
