#include "readouts.h"

#include <QComboBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include <cmath>

namespace quatviewer {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}

std::vector<lqapp::SchemeSpec> selectable_schemes()
{
    std::vector<lqapp::SchemeSpec> s;
    s.push_back({lqapp::Scheme::Slerp, LQ_EULER_EXTRINSIC_XYZ});
    s.push_back({lqapp::Scheme::Squad, LQ_EULER_EXTRINSIC_XYZ});
    s.push_back({lqapp::Scheme::Nlerp, LQ_EULER_EXTRINSIC_XYZ});
    for (int c = 0; c < LQ_EULER_COUNT; ++c) s.push_back({lqapp::Scheme::EulerLerp, static_cast<lq_euler>(c)});
    return s;
}

int scheme_index(const lqapp::SchemeSpec& spec)
{
    const auto all = selectable_schemes();
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].scheme == spec.scheme && (spec.scheme != lqapp::Scheme::EulerLerp || all[i].convention == spec.convention))
            return static_cast<int>(i);
    return -1;
}

QString orientation_text(lq_quatd q, lq_euler conv)
{
    QString s;
    s += QString::asprintf("quat   w %+.5f  x %+.5f\n       y %+.5f  z %+.5f\n", q.w, q.x, q.y, q.z);
    double e[3] = {0, 0, 0};
    int lock = 0;
    lq_quatd_to_euler(q, conv, e, &lock);
    s += QString::asprintf("euler  %s  %+8.3f° %+8.3f° %+8.3f°%s\n", lq_euler_name(conv), e[0] * kDeg, e[1] * kDeg,
                           e[2] * kDeg, lock ? "  (gimbal lock)" : "");
    lq_vec3d axis;
    double angle = 0;
    lq_quatd_to_axis_angle(q, &axis, &angle);
    s += QString::asprintf("axis   (%+.4f, %+.4f, %+.4f)  angle %.3f°\n", axis.x, axis.y, axis.z, angle * kDeg);
    const lq_mat3d m = lq_quatd_to_mat3(q);
    for (int r = 0; r < 3; ++r)
        s += QString::asprintf("%s [%+.4f %+.4f %+.4f]\n", r == 0 ? "matrix" : "      ", m.m[r][0], m.m[r][1], m.m[r][2]);
    return s.trimmed();
}

Readouts::Readouts(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    convention_ = new QComboBox;
    convention_->setObjectName("readout_convention");
    for (int c = 0; c < LQ_EULER_COUNT; ++c) convention_->addItem(lq_euler_name(static_cast<lq_euler>(c)));
    convention_->setCurrentIndex(LQ_EULER_INTRINSIC_XYZ);
    convention_->setToolTip("Convention of the Euler-angle readouts (lower case extrinsic, upper case intrinsic)");
    form->addRow("Euler readout", convention_);
    layout->addLayout(form);
    groups_layout_ = new QVBoxLayout;
    layout->addLayout(groups_layout_);
    layout->addStretch(1);
    connect(convention_, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
            [this](int) { show_orientations(last_); });
}

void Readouts::set_schemes(const std::vector<lqapp::SchemeSpec>& schemes)
{
    while (QLayoutItem* item = groups_layout_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    combos_.clear();
    texts_.clear();
    const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    const auto all = selectable_schemes();
    for (std::size_t v = 0; v < schemes.size(); ++v) {
        auto* box = new QGroupBox(QString("View %1").arg(QChar('A' + static_cast<int>(v))));
        auto* bl = new QVBoxLayout(box);
        auto* combo = new QComboBox;
        for (const auto& s : all) combo->addItem(QString::fromStdString(lqapp::scheme_label(s)));
        combo->setObjectName(QString("scheme_view_%1").arg(v));
        combo->setCurrentIndex(scheme_index(schemes[v]));
        combo->setToolTip("Interpolation scheme of this view");
        auto* text = new QLabel;
        text->setObjectName(QString("readout_view_%1").arg(v));
        text->setFont(mono);
        text->setTextInteractionFlags(Qt::TextSelectableByMouse);
        bl->addWidget(combo);
        bl->addWidget(text);
        groups_layout_->addWidget(box);
        const int view = static_cast<int>(v);
        connect(combo, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this, view](int i) {
            const auto all_schemes = selectable_schemes();
            if (i >= 0 && static_cast<std::size_t>(i) < all_schemes.size()) emit scheme_chosen(view, all_schemes[static_cast<std::size_t>(i)]);
        });
        combos_.push_back(combo);
        texts_.push_back(text);
    }
}

void Readouts::show_orientations(const std::vector<lq_quatd>& q)
{
    last_ = q;
    const auto conv = static_cast<lq_euler>(convention_->currentIndex());
    for (std::size_t v = 0; v < texts_.size() && v < q.size(); ++v) texts_[v]->setText(orientation_text(q[v], conv));
}

}  // namespace quatviewer
