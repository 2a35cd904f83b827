#pragma once

#include "core/Time.h"
#include "core/io/RawStream.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace inertialab {

/// A run of samples missing from a raw stream, found from a step of the 16-bit counter larger
/// than one sampling period.
struct CounterGap {
    std::size_t afterSample = 0;     ///< index of the last sample before the gap
    std::int64_t missingSamples = 0; ///< whole sampling periods lost
    TimeNs duration = 0;             ///< time between the two samples around the gap
};

/// Turns the 16-bit, 32768 Hz rolling counter into a monotonic time line. The counter wraps
/// every 2 s, so a gap longer than that cannot be seen and is read as a shorter one.
class CounterClock {
public:
    /// Ticks since the first sample, unwrapping each step modulo 65536.
    static std::vector<std::int64_t> unwrap(const std::vector<std::uint16_t>& counter);
    /// Ticks to ns (1 tick = 1e9/32768 ns = 30517.578125 ns), rounded to the nearest ns.
    static constexpr TimeNs ticksToNs(std::int64_t ticks) { return (ticks * 1953125 + 32) / 64; }
    /// Steps longer than 1.5 sampling periods, at a sampling rate in Hz.
    static std::vector<CounterGap> findGaps(const std::vector<std::uint16_t>& counter,
                                            double rateHz);
    /// Samples whose counter equals the previous one (the step is 0): a logging fault.
    static std::size_t countRepeats(const std::vector<std::uint16_t>& counter);
};

} // namespace inertialab
