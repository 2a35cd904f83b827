#include "core/simulate/NodeClock.h"

#include "core/io/RawStream.h"

#include <cmath>

namespace inertialab {

double NodeClock::periodTicks() const
{
    return kCounterHz / rateHz;
}

std::int64_t NodeClock::firstSlot() const
{
    // The sampling timer runs from the common reset: the node's first sample is the first
    // sampling instant after it was switched on.
    const double ownTicks = (startS - resetS) * kCounterHz * (1.0 + ppm * 1e-6);
    return static_cast<std::int64_t>(std::ceil(ownTicks / periodTicks()));
}

std::int64_t NodeClock::startTicks() const
{
    return ticksAt(0);
}

std::int64_t NodeClock::ticksAt(std::size_t k) const
{
    const auto slot = static_cast<double>(firstSlot() + static_cast<std::int64_t>(k));
    return static_cast<std::int64_t>(std::floor(slot * periodTicks()));
}

double NodeClock::timeOf(std::size_t k) const
{
    return resetS + static_cast<double>(ticksAt(k)) / (kCounterHz * (1.0 + ppm * 1e-6));
}

} // namespace inertialab
