#pragma once

#include "core/Time.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <optional>

namespace inertialab {

/// The one owner of the session's time cursor and its range; plots, the 3D view, the timeline
/// bar (and later video and annotations) follow its signals. Times are ns (core/Time.h).
/// Playback advances the cursor by the wall-clock time elapsed times the speed (negative:
/// backwards), so it keeps real time whatever the redraws cost; a loop range wraps it.
class TimelineController : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.1; ///< the slowest playback, x real time
    static constexpr double kMaxSpeed = 4.0; ///< the fastest

    explicit TimelineController(QObject* parent = nullptr);

    TimeRange range() const { return range_; }
    TimeNs cursor() const { return cursor_; }
    /// One frame: a sample at the session's rate (20 ms at 50 Hz).
    TimeNs frame() const { return frame_; }
    bool isPlaying() const { return timer_.isActive(); }
    /// x real time; negative plays backwards.
    double speed() const { return speed_; }
    std::optional<TimeRange> loop() const { return loop_; }
    /// The sample index at the cursor (from the range's start, at the frame rate).
    std::int64_t frameIndex() const;
    /// The sample nearest to `t` (the frame grid from the range's start), inside the range.
    TimeNs onGrid(TimeNs t) const;

public slots:
    /// The session's extent; the cursor is clamped into it. Stops playback and clears a loop.
    void setRange(inertialab::TimeRange range);
    void setFrame(inertialab::TimeNs frame);
    void setCursor(inertialab::TimeNs t);
    void play();
    void pause();
    void togglePlay();
    /// Clamped to kMinSpeed..kMaxSpeed in magnitude, sign kept.
    void setSpeed(double speed);
    /// Moves by whole frames (negative: back); pauses first, as video tools do.
    void stepFrames(int frames);
    void stepSeconds(double seconds);
    void toStart();
    void toEnd();
    /// J/K/L: forward doubles the forward speed (1x, 2x, 4x), backward the backward one;
    /// stop pauses.
    void shuttleForward();
    void shuttleBackward();
    void shuttleStop();
    /// Playback inside [range) only, wrapping at its end; nullopt plays the whole session.
    void setLoop(std::optional<inertialab::TimeRange> loop);

signals:
    void rangeChanged(inertialab::TimeRange range);
    void cursorChanged(inertialab::TimeNs t);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    void loopChanged(std::optional<inertialab::TimeRange> loop);

private:
    void tick();
    /// Where playback may go: the loop when set, else the range.
    TimeRange playRange() const;

    TimeRange range_;
    TimeNs cursor_ = 0;
    TimeNs frame_ = 20 * kNanosPerMilli;
    double speed_ = 1.0;
    std::optional<TimeRange> loop_;
    QTimer timer_;
    QElapsedTimer clock_;
    double carryNs_ = 0.0; ///< playback time not yet applied (below 1 ns)
};

} // namespace inertialab
