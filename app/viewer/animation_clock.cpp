#include "animation_clock.h"

#include <algorithm>
#include <cmath>

namespace quatviewer {

namespace {
constexpr double kStep = 1.0 / 30.0;
}

AnimationClock::AnimationClock(QObject* parent) : QObject(parent)
{
    timer_.setInterval(16);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &AnimationClock::tick);
}

void AnimationClock::set_range(double start, double end)
{
    start_ = std::isfinite(start) ? start : 0;
    end_ = std::isfinite(end) ? std::max(end, start_) : start_;
    set_time(time_);
}

void AnimationClock::set_time(double t)
{
    if (!std::isfinite(t)) return;
    time_ = std::clamp(t, start_, end_);
    emit time_changed(time_);
}

void AnimationClock::play()
{
    if (playing_) return;
    if (time_ >= end_ && !loop_) time_ = start_;
    playing_ = true;
    wall_.start();
    timer_.start();
    emit playing_changed(true);
}

void AnimationClock::pause()
{
    if (!playing_) return;
    playing_ = false;
    timer_.stop();
    emit playing_changed(false);
}

void AnimationClock::toggle()
{
    playing_ ? pause() : play();
}

void AnimationClock::step_forward()
{
    pause();
    set_time(time_ + kStep);
}

void AnimationClock::step_backward()
{
    pause();
    set_time(time_ - kStep);
}

void AnimationClock::set_loop(bool on)
{
    loop_ = on;
}

void AnimationClock::set_speed(double factor)
{
    if (std::isnan(factor)) return;
    speed_ = std::clamp(factor, 0.05, 20.0);
}

void AnimationClock::tick()
{
    const double dt = static_cast<double>(wall_.nsecsElapsed()) * 1e-9;
    wall_.restart();
    double t = time_ + dt * speed_;
    const double len = end_ - start_;
    if (t > end_) {
        if (loop_ && len > 0) {
            t = start_ + std::fmod(t - start_, len);
        } else {
            t = end_;
            time_ = t;
            emit time_changed(time_);
            pause();
            return;
        }
    }
    time_ = t;
    emit time_changed(time_);
}

}  // namespace quatviewer
