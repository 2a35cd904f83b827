#include "core/simulate/NodeClock.h"

#include "core/io/RawStream.h"

#include <cmath>

namespace inertialab {

std::int64_t NodeClock::startTicks() const
{
    return static_cast<std::int64_t>(
        std::floor((startS - resetS) * kCounterHz * (1.0 + ppm * 1e-6)));
}

std::int64_t NodeClock::ticksAt(std::size_t k) const
{
    const double period = kCounterHz / rateHz;
    return startTicks() + static_cast<std::int64_t>(std::floor(static_cast<double>(k) * period));
}

double NodeClock::timeOf(std::size_t k) const
{
    return resetS + static_cast<double>(ticksAt(k)) / (kCounterHz * (1.0 + ppm * 1e-6));
}

} // namespace inertialab
