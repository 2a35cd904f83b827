#include "core/calibration/StaticWindowFinder.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace inertialab {
namespace {

StaticWindow summarize(const RawStream& raw, std::size_t begin, std::size_t end)
{
    StaticWindow w;
    w.begin = begin;
    w.end = end;
    const auto n = static_cast<double>(end - begin);
    for (std::size_t c = 0; c < kChannelCount; ++c) {
        double sum = 0.0;
        for (std::size_t i = begin; i < end; ++i) {
            sum += raw.adc[i][c];
        }
        const double mean = sum / n;
        double squares = 0.0;
        for (std::size_t i = begin; i < end; ++i) {
            const double d = raw.adc[i][c] - mean;
            squares += d * d;
        }
        w.mean[c] = mean;
        w.stddev[c] = std::sqrt(squares / n);
    }
    return w;
}

} // namespace

StaticWindowFinder::StaticWindowFinder(double rateHz, StaticWindowParams params)
    : rateHz_(rateHz)
    , params_(params)
{
    assert(rateHz > 0.0);
}

std::vector<StaticWindow> StaticWindowFinder::find(const RawStream& raw) const
{
    const std::size_t n = raw.size();
    const auto window =
        std::max<std::size_t>(3, static_cast<std::size_t>(std::lround(params_.windowS * rateHz_)));
    const auto minLength = static_cast<std::size_t>(std::lround(params_.minDurationS * rateHz_));
    std::vector<StaticWindow> found;
    if (n < window) {
        return found;
    }

    // Prefix sums of x and x^2 per channel, relative to the first sample to keep them small.
    std::vector<std::array<double, 6>> sum(n + 1);
    std::vector<std::array<double, 6>> sumSq(n + 1);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < kChannelCount; ++c) {
            const double x = static_cast<double>(raw.adc[i][c]) - raw.adc[0][c];
            sum[i + 1][c] = sum[i][c] + x;
            sumSq[i + 1][c] = sumSq[i][c] + x * x;
        }
    }
    auto isStill = [&](std::size_t i) {
        const std::size_t lo = i >= window / 2 ? i - window / 2 : 0;
        const std::size_t hi = std::min(n, lo + window);
        const auto count = static_cast<double>(hi - lo);
        for (std::size_t c = 0; c < kChannelCount; ++c) {
            const double mean = (sum[hi][c] - sum[lo][c]) / count;
            const double var = (sumSq[hi][c] - sumSq[lo][c]) / count - mean * mean;
            const double limit = c < 3 ? params_.accelMaxStdCounts : params_.gyroMaxStdCounts;
            if (var > limit * limit) {
                return false;
            }
        }
        return true;
    };

    std::size_t runStart = 0;
    bool inRun = false;
    for (std::size_t i = 0; i <= n; ++i) {
        const bool still = i < n && isStill(i);
        if (still && !inRun) {
            runStart = i;
            inRun = true;
        } else if (!still && inRun) {
            inRun = false;
            if (i - runStart >= minLength) {
                found.push_back(summarize(raw, runStart, i));
            }
        }
    }
    return found;
}

} // namespace inertialab
