#include "core/io/CounterClock.h"

#include <cmath>

namespace inertialab {

std::vector<std::int64_t> CounterClock::unwrap(const std::vector<std::uint16_t>& counter)
{
    std::vector<std::int64_t> ticks(counter.size());
    std::int64_t total = 0;
    for (std::size_t i = 1; i < counter.size(); ++i) {
        total += static_cast<std::uint16_t>(counter[i] - counter[i - 1]);
        ticks[i] = total;
    }
    return ticks;
}

std::vector<CounterGap> CounterClock::findGaps(const std::vector<std::uint16_t>& counter,
                                               double rateHz)
{
    std::vector<CounterGap> gaps;
    const double period = kCounterHz / rateHz; // ticks per sample, 655.36 at 50 Hz
    for (std::size_t i = 1; i < counter.size(); ++i) {
        const auto step = static_cast<std::uint16_t>(counter[i] - counter[i - 1]);
        if (step > 1.5 * period) {
            gaps.push_back({i - 1, static_cast<std::int64_t>(std::llround(step / period)) - 1,
                            ticksToNs(step)});
        }
    }
    return gaps;
}

std::size_t CounterClock::countRepeats(const std::vector<std::uint16_t>& counter)
{
    std::size_t repeats = 0;
    for (std::size_t i = 1; i < counter.size(); ++i) {
        repeats += counter[i] == counter[i - 1] ? 1 : 0;
    }
    return repeats;
}

} // namespace inertialab
