#pragma once

#include <cstddef>
#include <cstdint>

namespace inertialab {

/// When a node samples. All counters are reset together at session time `resetS` (before the
/// first node starts); the node's crystal runs `ppm` fast; it starts logging at `startS` and then
/// takes a sample every 32768/rate of its own ticks (655.36 at 50 Hz, accumulated exactly and
/// truncated to whole ticks as a timer interrupt does). Times are seconds of true session time.
struct NodeClock {
    double resetS = 0.0;
    double startS = 0.0;
    double ppm = 0.0;
    double rateHz = 50.0;

    /// Own ticks since the reset at the first sample.
    std::int64_t startTicks() const;
    /// Own ticks since the reset at sample k.
    std::int64_t ticksAt(std::size_t k) const;
    /// True session time of sample k, s.
    double timeOf(std::size_t k) const;
    /// The 16-bit counter value logged with sample k.
    std::uint16_t counterAt(std::size_t k) const
    {
        return static_cast<std::uint16_t>(ticksAt(k) & 0xFFFF);
    }
};

} // namespace inertialab
