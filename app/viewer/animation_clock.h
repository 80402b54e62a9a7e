// Playback time for the window: play/pause, step, scrub, loop and speed.
// Driven by a QTimer; the time advances by the wall-clock time between
// ticks times the speed, so a slow frame does not slow the animation.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace quatviewer {

class AnimationClock : public QObject {
    Q_OBJECT
public:
    explicit AnimationClock(QObject* parent = nullptr);

    // The range [start, end]; the time is clamped into it. end < start is
    // treated as end = start.
    void set_range(double start, double end);
    double start() const { return start_; }
    double end() const { return end_; }
    double time() const { return time_; }
    bool playing() const { return playing_; }
    bool looping() const { return loop_; }
    double speed() const { return speed_; }

public slots:
    void set_time(double t);
    void play();
    void pause();
    void toggle();
    // One step of 1/30 s of animation time (times the speed's sign).
    void step_forward();
    void step_backward();
    void set_loop(bool on);
    // Speed factor, clamped to [0.05, 20]; NaN keeps the old one.
    void set_speed(double factor);

signals:
    void time_changed(double t);
    void playing_changed(bool playing);

private slots:
    void tick();

private:
    QTimer timer_;
    QElapsedTimer wall_;
    double start_ = 0, end_ = 1, time_ = 0, speed_ = 1;
    bool playing_ = false, loop_ = true;
};

}  // namespace quatviewer
