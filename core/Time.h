#pragma once

#include <cstdint>
#include <string>

namespace inertialab {

/// Time in the model: signed 64-bit nanoseconds from the session origin (negative values are
/// legal, e.g. a video that starts before the sensors). Never double seconds.
using TimeNs = std::int64_t;

constexpr TimeNs kNanosPerSecond = 1'000'000'000;
constexpr TimeNs kNanosPerMilli = 1'000'000;

/// A half-open interval [begin, end) of session time.
struct TimeRange {
    TimeNs begin = 0;
    TimeNs end = 0;

    TimeNs duration() const { return end - begin; }
    bool isEmpty() const { return end <= begin; }
    bool contains(TimeNs t) const { return t >= begin && t < end; }
};

/// "h:mm:ss.mmm" (hours only when non-zero), with a leading '-' for negative times. The one
/// formatting helper for times shown to users.
std::string formatTime(TimeNs t);

/// The wall clock now as ISO 8601 UTC to the second ("2026-12-14T01:20:00Z"): when an
/// annotation was made, when a file was written.
std::string utcNowIso8601();

/// Seconds as double, for display and statistics only.
constexpr double toSeconds(TimeNs t)
{
    return static_cast<double>(t) / 1e9;
}

} // namespace inertialab
