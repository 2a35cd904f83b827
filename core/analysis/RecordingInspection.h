#pragma once

#include "core/Time.h"
#include "core/io/CounterClock.h"
#include "core/io/NodeRecording.h"

#include <array>
#include <cstddef>
#include <vector>

namespace inertialab {

/// What `inspect` reports for one node file: size, duration and data-quality counts.
struct RecordingInspection {
    std::size_t samples = 0;
    TimeNs duration = 0;          ///< first to last sample
    double measuredRateHz = 0.0;  ///< (samples - 1) / duration
    std::vector<CounterGap> gaps; ///< raw streams only
    std::int64_t missingSamples = 0;
    std::size_t repeatedTimestamps = 0;
    /// Per channel, samples at the ADC rails (0 or 4095): the reading was clipped.
    std::array<std::size_t, 6> clipped{};
    std::size_t clippedSamples = 0; ///< samples with any channel clipped
    /// The file's last line, cut off mid-write and left out; 0 when it ends cleanly.
    std::int64_t cutOffLine = 0;

    static RecordingInspection of(const NodeRecording& recording);
};

} // namespace inertialab
