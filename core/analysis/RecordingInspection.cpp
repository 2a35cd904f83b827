#include "core/analysis/RecordingInspection.h"

namespace inertialab {

RecordingInspection RecordingInspection::of(const NodeRecording& recording)
{
    RecordingInspection r;
    r.samples = recording.size();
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
        r.duration = recording.physical->time.back();
    }
    if (r.duration > 0 && r.samples > 1) {
        r.measuredRateHz = static_cast<double>(r.samples - 1) / toSeconds(r.duration);
    }
    return r;
}

} // namespace inertialab
