#include "core/calibration/CalibrationEstimator.h"

#include "core/Error.h"

#include <cmath>
#include <cstdio>

namespace inertialab {
namespace {

constexpr const char* kAxis[3] = {"x", "y", "z"};

std::string counts(double v)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f", v);
    return buffer;
}

} // namespace

CalibrationEstimator::CalibrationEstimator(double rateHz, CalibrationParams params)
    : rateHz_(rateHz)
    , params_(params)
{
}

CalibrationResult CalibrationEstimator::estimate(const RawStream& raw,
                                                 const std::filesystem::path& file) const
{
    CalibrationResult result;
    result.windows = StaticWindowFinder(rateHz_, params_.still).find(raw);
    if (result.windows.empty()) {
        throw CalibrationError("no still stretch of at least " +
                                   counts(params_.still.minDurationS) +
                                   " s was found; a calibration recording needs the node lying "
                                   "still with each axis up and then down.",
                               file);
    }
    NodeCalibration& c = result.calibration;
    for (int a = 0; a < 3; ++a) {
        std::size_t hi = 0;
        std::size_t lo = 0;
        for (std::size_t w = 1; w < result.windows.size(); ++w) {
            if (result.windows[w].mean[a] > result.windows[hi].mean[a]) {
                hi = w;
            }
            if (result.windows[w].mean[a] < result.windows[lo].mean[a]) {
                lo = w;
            }
        }
        c.accelPlus1g[a] = result.windows[hi].mean[a];
        c.accelMinus1g[a] = result.windows[lo].mean[a];
        result.plusWindow[a] = hi;
        result.minusWindow[a] = lo;
        if (c.accelPlus1g[a] - c.accelMinus1g[a] < params_.minAccelSpanCounts) {
            throw CalibrationError(
                std::string("the accelerometer ") + kAxis[a] + " axis reads about the same in " +
                    "every still pose (+1 g " + counts(c.accelPlus1g[a]) + " and -1 g " +
                    counts(c.accelMinus1g[a]) + " counts, " +
                    std::to_string(result.windows.size()) +
                    " still stretches found), so eq 5.1 has no scale; record the node still with "
                    "the " +
                    kAxis[a] + " axis up and with it down.",
                file);
        }
    }
    // Each axis's pose should have the other two axes near 0 g; otherwise the node was tilted.
    for (int a = 0; a < 3; ++a) {
        for (const std::size_t w : {result.plusWindow[a], result.minusWindow[a]}) {
            for (int other = 0; other < 3; ++other) {
                const double g = c.accelG(other, result.windows[w].mean[other]);
                if (other != a && std::abs(g) > params_.maxCrossAxisG) {
                    char buffer[200];
                    std::snprintf(buffer, sizeof buffer,
                                  "in the %s-axis %s pose (samples %zu-%zu) the %s axis reads "
                                  "%.2f g; the node was not level.",
                                  kAxis[a], w == result.plusWindow[a] ? "+1 g" : "-1 g",
                                  result.windows[w].begin, result.windows[w].end, kAxis[other], g);
                    result.warnings.emplace_back(buffer);
                }
            }
        }
    }
    // Gyroscope zero level: mean over every still window, weighted by its length.
    std::array<double, 3> sum{};
    double total = 0.0;
    for (const StaticWindow& w : result.windows) {
        for (int a = 0; a < 3; ++a) {
            sum[a] += w.mean[3 + a] * static_cast<double>(w.size());
        }
        total += static_cast<double>(w.size());
    }
    for (int a = 0; a < 3; ++a) {
        c.gyroZero[a] = sum[a] / total;
        c.gyroCountsPerDegS[a] = params_.gyroCountsPerDegS;
    }
    c.source = "calibrated from " + file.filename().string() + " (" +
               std::to_string(result.windows.size()) + " still poses)";
    c.factoryDefaults = false;
    return result;
}

} // namespace inertialab
