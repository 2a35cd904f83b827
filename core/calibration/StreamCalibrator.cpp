#include "core/calibration/StreamCalibrator.h"

#include "core/io/CounterClock.h"

#include <numbers>

namespace inertialab {

CalibratedStream StreamCalibrator::apply(const RawStream& raw, const NodeCalibration& calibration)
{
    CalibratedStream out;
    const std::vector<std::int64_t> ticks = CounterClock::unwrap(raw.counter);
    out.reserve(raw.size());

    // Precompute per-axis linear maps counts -> SI: value = gain * (counts - offset).
    std::array<double, 3> accGain{};
    std::array<double, 3> accOffset{};
    std::array<double, 3> gyrGain{};
    constexpr double kRadPerDeg = std::numbers::pi / 180.0;
    for (int a = 0; a < 3; ++a) {
        accGain[a] = calibration.accelGPerCount(a) * kStandardGravity;
        accOffset[a] = calibration.accelMidpoint(a);
        gyrGain[a] = kRadPerDeg / calibration.gyroCountsPerDegS[a];
    }
    for (std::size_t i = 0; i < raw.size(); ++i) {
        const AdcSample& s = raw.adc[i];
        out.time.push_back(CounterClock::ticksToNs(ticks[i]));
        out.acc.emplace_back(accGain[0] * (s[0] - accOffset[0]), accGain[1] * (s[1] - accOffset[1]),
                             accGain[2] * (s[2] - accOffset[2]));
        out.gyr.emplace_back(gyrGain[0] * (s[3] - calibration.gyroZero[0]),
                             gyrGain[1] * (s[4] - calibration.gyroZero[1]),
                             gyrGain[2] * (s[5] - calibration.gyroZero[2]));
    }
    return out;
}

CalibratedStream StreamCalibrator::apply(const NodeRecording& recording,
                                         const NodeCalibration& calibration)
{
    if (recording.raw) {
        return apply(*recording.raw, calibration);
    }
    return recording.physical ? *recording.physical : CalibratedStream{};
}

} // namespace inertialab
