#include "widgets/TimelineController.h"

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {
constexpr int kTickMs = 16; ///< playback ticks, about 60 per second
}

TimelineController::TimelineController(QObject* parent)
    : QObject(parent)
{
    timer_.setInterval(kTickMs);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &TimelineController::tick);
}

std::int64_t TimelineController::frameIndex() const
{
    return frame_ > 0 ? (cursor_ - range_.begin + frame_ / 2) / frame_ : 0;
}

void TimelineController::setRange(TimeRange range)
{
    pause();
    setLoop(std::nullopt);
    range_ = range;
    emit rangeChanged(range_);
    setCursor(cursor_);
}

void TimelineController::setFrame(TimeNs frame)
{
    frame_ = std::max<TimeNs>(1, frame);
}

void TimelineController::setCursor(TimeNs t)
{
    const TimeNs clamped =
        range_.isEmpty() ? range_.begin : std::clamp(t, range_.begin, range_.end);
    if (clamped == cursor_) {
        return;
    }
    cursor_ = clamped;
    emit cursorChanged(cursor_);
}

void TimelineController::play()
{
    if (range_.isEmpty() || timer_.isActive()) {
        return;
    }
    const TimeRange r = playRange();
    // At the end going forwards (or the start going backwards) playing starts over; outside
    // the loop it starts at the loop.
    if (loop_ && !loop_->contains(cursor_)) {
        setCursor(speed_ > 0 ? r.begin : r.end);
    } else if (speed_ > 0 && cursor_ >= r.end) {
        setCursor(r.begin);
    } else if (speed_ < 0 && cursor_ <= r.begin) {
        setCursor(r.end);
    }
    carryNs_ = 0.0;
    clock_.start();
    timer_.start();
    emit playingChanged(true);
}

void TimelineController::pause()
{
    if (!timer_.isActive()) {
        return;
    }
    timer_.stop();
    emit playingChanged(false);
}

void TimelineController::togglePlay()
{
    if (isPlaying()) {
        pause();
    } else {
        play();
    }
}

void TimelineController::setSpeed(double speed)
{
    const double magnitude = std::clamp(std::abs(speed), kMinSpeed, kMaxSpeed);
    const double next = speed < 0 ? -magnitude : magnitude;
    if (next == speed_) {
        return;
    }
    speed_ = next;
    emit speedChanged(speed_);
}

TimeNs TimelineController::onGrid(TimeNs t) const
{
    if (range_.isEmpty() || frame_ <= 0) {
        return t;
    }
    const auto k = static_cast<TimeNs>(
        std::llround(static_cast<double>(t - range_.begin) / static_cast<double>(frame_)));
    return std::clamp(range_.begin + k * frame_, range_.begin, range_.end);
}

void TimelineController::stepFrames(int frames)
{
    pause();
    // Land on the frame grid, so that stepping from anywhere shows whole samples.
    const std::int64_t target = frameIndex() + frames;
    setCursor(range_.begin + target * frame_);
}

void TimelineController::stepSeconds(double seconds)
{
    pause();
    setCursor(cursor_ + static_cast<TimeNs>(std::llround(seconds * 1e9)));
}

void TimelineController::toStart()
{
    pause();
    setCursor(range_.begin);
}

void TimelineController::toEnd()
{
    pause();
    setCursor(range_.end);
}

void TimelineController::shuttleForward()
{
    if (isPlaying() && speed_ > 0) {
        setSpeed(std::min(kMaxSpeed, speed_ * 2.0));
        return;
    }
    setSpeed(1.0);
    play();
}

void TimelineController::shuttleBackward()
{
    if (isPlaying() && speed_ < 0) {
        setSpeed(std::max(-kMaxSpeed, speed_ * 2.0));
        return;
    }
    pause();
    setSpeed(-1.0);
    play();
}

void TimelineController::shuttleStop()
{
    pause();
}

void TimelineController::setLoop(std::optional<TimeRange> loop)
{
    if (loop && loop->isEmpty()) {
        loop.reset();
    }
    if (loop) {
        loop = TimeRange{std::max(loop->begin, range_.begin), std::min(loop->end, range_.end)};
    }
    const bool same = loop_.has_value() == loop.has_value() &&
                      (!loop || (loop_->begin == loop->begin && loop_->end == loop->end));
    if (same) {
        return;
    }
    loop_ = loop;
    emit loopChanged(loop_);
}

TimeRange TimelineController::playRange() const
{
    return loop_ ? *loop_ : range_;
}

void TimelineController::tick()
{
    const auto elapsedNs = static_cast<double>(clock_.nsecsElapsed());
    clock_.restart();
    carryNs_ += elapsedNs * speed_;
    const auto step = static_cast<TimeNs>(carryNs_);
    carryNs_ -= static_cast<double>(step);
    const TimeRange r = playRange();
    TimeNs next = cursor_ + step;
    if (loop_) {
        const TimeNs length = std::max<TimeNs>(1, r.duration());
        // Into [begin, end) either way round (a negative remainder wraps from the end).
        next = r.begin + (((next - r.begin) % length) + length) % length;
        setCursor(next);
        return;
    }
    if ((speed_ > 0 && next >= r.end) || (speed_ < 0 && next <= r.begin)) {
        setCursor(std::clamp(next, r.begin, r.end));
        pause();
        return;
    }
    setCursor(next);
}

} // namespace inertialab
