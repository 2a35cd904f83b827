#include "core/sync/ZeroErrorCompensation.h"

#include "core/Error.h"

#include <cmath>
#include <numbers>

namespace inertialab {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

Eigen::Vector3d meanRate(const CalibratedStream& s, std::size_t begin, std::size_t end)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = begin; i < end; ++i) {
        sum += s.gyr[i];
    }
    return end > begin ? Eigen::Vector3d(sum / static_cast<double>(end - begin)) : sum;
}

/// Largest per-axis standard deviation of the rate over [begin, end), deg/s.
double spread(const CalibratedStream& s, std::size_t begin, std::size_t end)
{
    const Eigen::Vector3d mean = meanRate(s, begin, end);
    Eigen::Vector3d squares = Eigen::Vector3d::Zero();
    for (std::size_t i = begin; i < end; ++i) {
        squares += (s.gyr[i] - mean).cwiseAbs2();
    }
    return std::sqrt(squares.maxCoeff() /
                     static_cast<double>(std::max<std::size_t>(1, end - begin))) *
           kDegPerRad;
}

/// Runs of samples whose 1 s neighbourhood has a rate spread under the limit, in [from, to).
std::pair<std::size_t, std::size_t> longestStill(const CalibratedStream& s, std::size_t from,
                                                 std::size_t to, std::size_t window, double limit)
{
    std::pair<std::size_t, std::size_t> best{0, 0};
    std::size_t runStart = from;
    bool inRun = false;
    for (std::size_t i = from; i + window <= to; i += window / 2) {
        const bool still = spread(s, i, i + window) <= limit;
        if (still && !inRun) {
            runStart = i;
            inRun = true;
        }
        const bool last = i + window + window / 2 > to;
        if ((!still || last) && inRun) {
            const std::size_t end = still ? i + window : i;
            if (end - runStart > best.second - best.first) {
                best = {runStart, end};
            }
            inRun = false;
        }
    }
    return best;
}

} // namespace

ZeroErrorReport ZeroErrorReport::measure(const CalibratedStream& stream, std::size_t motionOnset,
                                         double rateHz, const ZeroErrorParams& params)
{
    ZeroErrorReport r;
    const auto window = static_cast<std::size_t>(std::lround(params.windowS * rateHz));
    const auto margin = static_cast<std::size_t>(std::lround(params.marginS * rateHz));
    const auto second = static_cast<std::size_t>(std::lround(rateHz));
    motionOnset = std::min(motionOnset, stream.size());
    // The protocol's window: the 5 s just before the motion, less a margin.
    if (motionOnset >= window + margin &&
        spread(stream, motionOnset - margin - window, motionOnset - margin) <= params.maxStdDegS) {
        r.windowBegin = motionOnset - margin - window;
        r.windowEnd = motionOnset - margin;
        // The subject is usually still for longer (while the nodes start): a longer window
        // averages the noise down (0.29 deg/s noise: 0.018 deg/s over 5 s, 0.01 over 15 s).
        while (r.windowBegin >= second &&
               spread(stream, r.windowBegin - second, r.windowBegin) <= params.maxStdDegS) {
            r.windowBegin -= second;
        }
    } else {
        const auto still = longestStill(stream, 0, motionOnset > margin ? motionOnset - margin : 0,
                                        second, params.maxStdDegS);
        if (still.second - still.first < second) {
            throw Error("no still stretch of at least 1 s before the motion starts (sample " +
                        std::to_string(motionOnset) +
                        "), so the gyroscope's zero error cannot be measured.");
        }
        r.windowBegin = still.first;
        r.windowEnd = still.second;
    }
    r.before = meanRate(stream, r.windowBegin, r.windowEnd);
    r.offset = r.before;
    // The check: the first still stretch of at least the window's length after the motion.
    const auto after =
        longestStill(stream, std::min(stream.size(), motionOnset + second),
                     std::min(stream.size(), motionOnset + 60 * second), second, params.maxStdDegS);
    if (after.second - after.first >= 3 * second) {
        // Leave out half a second at each end: the slow tails of movements are below the
        // spread limit but not still.
        r.checkBegin = after.first + second / 2;
        r.checkEnd = after.second - second / 2;
        r.after = meanRate(stream, r.checkBegin, r.checkEnd) - r.offset;
    } else {
        // Only one still stretch: estimate on its first half, check on its second.
        const std::size_t half = r.windowBegin + (r.windowEnd - r.windowBegin) / 2;
        r.checkBegin = half;
        r.checkEnd = r.windowEnd;
        r.after = meanRate(stream, half, r.windowEnd) - meanRate(stream, r.windowBegin, half);
    }
    return r;
}

CalibratedStream ZeroErrorReport::apply(const CalibratedStream& stream) const
{
    CalibratedStream out = stream;
    for (Eigen::Vector3d& w : out.gyr) {
        w -= offset;
    }
    return out;
}

} // namespace inertialab
