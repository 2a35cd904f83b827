#pragma once

#include "core/io/RawStream.h"

#include <array>
#include <cstddef>
#include <vector>

namespace inertialab {

/// A stretch of samples [begin, end) in which the node did not move, with per-channel means and
/// standard deviations in counts (channel order of RawStream).
struct StaticWindow {
    std::size_t begin = 0;
    std::size_t end = 0;
    std::array<double, 6> mean{};
    std::array<double, 6> stddev{};

    std::size_t size() const { return end - begin; }
};

struct StaticWindowParams {
    double windowS = 1.0;           ///< s, length of the moving window the spread is taken over
    double accelMaxStdCounts = 6.0; ///< counts (~0.023 g at 0.0038 g/count)
    double gyroMaxStdCounts = 6.0;  ///< counts (~2.2 deg/s at 2.731 counts per deg/s)
    double minDurationS = 5.0;      ///< s, shortest still stretch reported (thesis poses: ~20 s)
};

/// Finds the still stretches of a raw recording: samples whose surrounding window has every
/// channel's standard deviation under its limit, grouped into runs of at least minDurationS.
class StaticWindowFinder {
public:
    StaticWindowFinder(double rateHz, StaticWindowParams params = {});
    std::vector<StaticWindow> find(const RawStream& raw) const;

private:
    double rateHz_;
    StaticWindowParams params_;
};

} // namespace inertialab
