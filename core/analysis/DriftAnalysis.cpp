#include "core/analysis/DriftAnalysis.h"

#include "core/Error.h"
#include "core/io/CounterClock.h"

#include <cmath>
#include <cstdio>

namespace inertialab {

DriftReport DriftReport::analyse(const RawStream& raw, const NodeCalibration& calibration,
                                 double rateHz, const DriftParams& params,
                                 const std::filesystem::path& file)
{
    DriftReport report;
    report.samples = raw.size();
    report.windowS = params.windowS;
    const auto window = static_cast<std::size_t>(std::lround(params.windowS * rateHz));
    if (window == 0 || raw.size() < 2 * window) {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer,
                      "the recording has %zu samples (%.1f s); a drift test compares its first "
                      "and last %.0f s, so it needs at least %zu.",
                      raw.size(), static_cast<double>(raw.size()) / rateHz, params.windowS,
                      2 * window);
        throw CalibrationError(buffer, file);
    }
    // Time from the counter, so dropped samples do not bend the slope.
    const std::vector<std::int64_t> ticks = CounterClock::unwrap(raw.counter);
    const double hoursPerTick = 1.0 / (kCounterHz * 3600.0);
    report.durationS = static_cast<double>(ticks.back()) / kCounterHz;

    const std::size_t n = raw.size();
    double tMean = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        tMean += static_cast<double>(ticks[i]) * hoursPerTick;
    }
    tMean /= static_cast<double>(n);

    for (std::size_t c = 0; c < kChannelCount; ++c) {
        ChannelDrift& d = report.channels[c];
        double begin = 0.0;
        double end = 0.0;
        for (std::size_t i = 0; i < window; ++i) {
            begin += raw.adc[i][c];
            end += raw.adc[n - window + i][c];
        }
        d.beginMeanCounts = begin / static_cast<double>(window);
        d.endMeanCounts = end / static_cast<double>(window);
        d.rawError = d.beginMeanCounts - d.endMeanCounts;

        double yMean = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            yMean += raw.adc[i][c];
        }
        yMean /= static_cast<double>(n);
        double sxy = 0.0;
        double sxx = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double dt = static_cast<double>(ticks[i]) * hoursPerTick - tMean;
            sxy += dt * (raw.adc[i][c] - yMean);
            sxx += dt * dt;
        }
        d.slopeCountsPerHour = sxx > 0.0 ? sxy / sxx : 0.0;

        const int axis = static_cast<int>(c % 3);
        d.sensitivity =
            c < 3 ? calibration.accelGPerCount(axis) : 1.0 / calibration.gyroCountsPerDegS[axis];
        d.physicalError = d.rawError * d.sensitivity;
        d.slopePhysicalPerHour = d.slopeCountsPerHour * d.sensitivity;
    }
    return report;
}

} // namespace inertialab
