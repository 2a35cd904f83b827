#include "core/sync/MotionOnsetDetector.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace inertialab {

std::optional<MotionOnset> MotionOnsetDetector::find(const CalibratedStream& stream,
                                                     std::size_t from) const
{
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    const std::size_t n = stream.size();
    const std::size_t w = params_.window;
    std::vector<double> s(n);
    for (std::size_t i = 0; i < n; ++i) {
        s[i] = stream.gyr[i].cwiseAbs().sum() * kDegPerRad;
    }
    // Prefix sums make each window mean O(1).
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        prefix[i + 1] = prefix[i] + s[i];
    }
    auto mean = [&](std::size_t a, std::size_t b) { // [a, b]
        return (prefix[b + 1] - prefix[a]) / static_cast<double>(b - a + 1);
    };
    MotionOnset onset;
    for (std::size_t x = from; x + 2 * w + 1 < n; ++x) {
        if (s[x] <= params_.h1DegS) {
            continue;
        }
        const double score =
            params_.a1 * mean(x, x + w) + params_.a2 * mean(x + w + 1, x + 2 * w + 1);
        if (score > params_.h2DegS) {
            onset.sample = x;
            onset.score = score;
            return onset;
        }
        ++onset.rejectedPeaks;
    }
    return std::nullopt;
}

} // namespace inertialab
