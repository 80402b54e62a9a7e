// The per-view panel: a combo box choosing the view's scheme and live text
// readouts of its current orientation as a quaternion, Euler angles (in a
// convention chosen once for all views), axis–angle and rotation matrix.
// Object names (for tests and style sheets): readout_convention, and per
// view v: scheme_view_<v> (the combo box), readout_view_<v> (the text).
#pragma once

#include "common/keyframes.h"

#include <QWidget>

#include <vector>

class QComboBox;
class QLabel;
class QVBoxLayout;

namespace quatviewer {

// The 27 schemes a view can use, in combo-box order: SLERP, squad, nlerp,
// then Euler lerp in each of the 24 conventions (lq_euler order).
std::vector<lqapp::SchemeSpec> selectable_schemes();
int scheme_index(const lqapp::SchemeSpec& spec);  // -1 when not in the list

// The readout text of q: quaternion, Euler angles in `conv` (degrees, with
// a gimbal-lock note), axis–angle and the 3×3 matrix, row by row.
QString orientation_text(lq_quatd q, lq_euler conv);

class Readouts : public QWidget {
    Q_OBJECT
public:
    explicit Readouts(QWidget* parent = nullptr);

    // One group (combo + text) per scheme, replacing the old ones.
    void set_schemes(const std::vector<lqapp::SchemeSpec>& schemes);
    // The orientations of the views, in view order.
    void show_orientations(const std::vector<lq_quatd>& q);

signals:
    void scheme_chosen(int view, lqapp::SchemeSpec spec);

private:
    QComboBox* convention_ = nullptr;
    QVBoxLayout* groups_layout_ = nullptr;
    std::vector<QComboBox*> combos_;
    std::vector<QLabel*> texts_;
    std::vector<lq_quatd> last_;
};

}  // namespace quatviewer
