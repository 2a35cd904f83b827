#pragma once

#include "core/io/CalibratedStream.h"

namespace inertialab {

/// A node recorded at another rate than its session's (an APDM set at 128 Hz beside SHIMMER
/// nodes at 50 Hz), brought to the session's: first low-passed when the new rate is lower
/// (zero-phase second-order Butterworth at 0.4 x the new rate, below its Nyquist frequency, so
/// that faster motion does not alias), then linearly interpolated at k / rate from the first
/// sample. A new sample whose neighbours lie more than 1.5 of the old periods apart (a dropped
/// run) is left out, so that synchronization still bridges the gap and flags it.
class RateConverter {
public:
    static CalibratedStream convert(const CalibratedStream& stream, double fromHz, double toHz);
};

} // namespace inertialab
