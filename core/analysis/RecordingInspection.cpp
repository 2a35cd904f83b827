#include "core/analysis/RecordingInspection.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace inertialab {

RecordingInspection RecordingInspection::of(const NodeRecording& recording)
{
    RecordingInspection r;
    r.samples = recording.size();
    r.cutOffLine = recording.cutOffLine;
    if (recording.raw) {
        const RawStream& raw = *recording.raw;
        const std::vector<std::int64_t> ticks = CounterClock::unwrap(raw.counter);
        r.duration = ticks.empty() ? 0 : CounterClock::ticksToNs(ticks.back());
        r.gaps = CounterClock::findGaps(raw.counter, recording.nominalRateHz);
        for (const CounterGap& g : r.gaps) {
            r.missingSamples += g.missingSamples;
        }
        r.repeatedTimestamps = CounterClock::countRepeats(raw.counter);
        for (const AdcSample& s : raw.adc) {
            bool any = false;
            for (std::size_t c = 0; c < kChannelCount; ++c) {
                const bool clipped = s[c] == 0 || s[c] == kAdcMax;
                r.clipped[c] += clipped ? 1 : 0;
                any = any || clipped;
            }
            r.clippedSamples += any ? 1 : 0;
        }
    } else if (recording.physical && !recording.physical->time.empty()) {
        const std::vector<TimeNs>& time = recording.physical->time;
        r.duration = time.back();
        // Time stamps in ns (Consensys): a step over 1.5 typical steps lost samples, as a
        // counter's does.
        if (time.size() > 2) {
            std::vector<TimeNs> steps(time.size() - 1);
            for (std::size_t i = 1; i < time.size(); ++i) {
                steps[i - 1] = time[i] - time[i - 1];
            }
            const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
            std::nth_element(steps.begin(), mid, steps.end());
            const auto period = static_cast<double>(*mid);
            for (std::size_t i = 1; period > 0 && i < time.size(); ++i) {
                const auto step = static_cast<double>(time[i] - time[i - 1]);
                if (step > 1.5 * period) {
                    const auto missing = static_cast<std::int64_t>(std::llround(step / period)) - 1;
                    r.gaps.push_back({i - 1, missing, time[i] - time[i - 1]});
                    r.missingSamples += missing;
                }
            }
        }
    }
    if (r.duration > 0 && r.samples > 1) {
        r.measuredRateHz = static_cast<double>(r.samples - 1) / toSeconds(r.duration);
    }
    return r;
}

} // namespace inertialab
