#pragma once

#include <cstddef>
#include <cstdint>

namespace inertialab {

/// When a node samples. All counters are reset together at session time `resetS` (before the
/// first node starts) and every node's sampling timer runs from that reset: sampling instants are
/// the slots j = 0, 1, 2, ... at floor(j x 32768/rate) of the node's own ticks (655.36 at 50 Hz,
/// so steps of 655 or 656). A node switched on at `startS` logs from the next slot on, so nodes
/// that sample at the same instant log the same counter value (what the thesis's fine
/// synchronization relies on, 6.1.2). The crystal runs `ppm` fast. Times are seconds of true
/// session time.
struct NodeClock {
    double resetS = 0.0;
    double startS = 0.0;
    double ppm = 0.0;
    double rateHz = 50.0;

    /// Own ticks per sampling slot.
    double periodTicks() const;
    /// Slot index (since the reset) of the first sample.
    std::int64_t firstSlot() const;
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
