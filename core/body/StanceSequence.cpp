#include "core/body/StanceSequence.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inertialab {

std::vector<std::uint8_t>
StanceSequence::of(const std::vector<std::array<Eigen::Vector3d, 2>>& ankles,
                   const std::vector<Eigen::Vector3d>& forward, double rateHz, const Costs& costs)
{
    const std::size_t n = ankles.size();
    std::vector<std::uint8_t> stance(n, 0);
    if (n == 0) {
        return stance;
    }
    const std::uint8_t lower = ankles[0][1].z() < ankles[0][0].z() ? 1 : 0;
    if (n == 1) {
        stance[0] = lower;
        return stance;
    }
    // The hip's step into frame t with foot f planted: the foot keeps its place, so the hip
    // moves by minus the foot's step relative to it. Taken from the ankles averaged over
    // kSmoothingS either side: the estimates' frame-to-frame noise, twice differenced, would
    // otherwise outweigh a slow gait's changes of pace.
    const auto half = static_cast<std::size_t>(std::max(1L, std::lround(kSmoothingS * rateHz)));
    // The same motion at another rate: steps scale with 1/rate, so squared step changes summed
    // over the frames with 1/rate^3 and squared steps with 1/rate.
    const double r = rateHz / 50.0;
    const double paceWeight = r * r * r;
    const double backWeight = costs.backward * r;
    std::vector<std::array<Eigen::Vector3d, 2>> smooth(n);
    for (std::size_t t = 0; t < n; ++t) {
        const std::size_t from = t >= half ? t - half : 0;
        const std::size_t to = std::min(n - 1, t + half);
        for (int f = 0; f < 2; ++f) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (std::size_t k = from; k <= to; ++k) {
                sum += ankles[k][f];
            }
            smooth[t][f] = sum / static_cast<double>(to - from + 1);
        }
    }
    auto step = [&](std::size_t t, int f) -> Eigen::Vector3d {
        return smooth[t - 1][f] - smooth[t][f];
    };
    auto backward = [&](std::size_t t, const Eigen::Vector3d& hipStep) {
        const double back = std::min(0.0, hipStep.dot(forward[t]));
        return backWeight * back * back;
    };
    // State at frame t (t >= 1): the foot planted over the step into t. The body starts at
    // rest, so the first step's cost is its own square; frame 0 takes frame 1's foot, with
    // the lower ankle preferred when the two are alike.
    std::array<double, 2> cost{};
    for (int f = 0; f < 2; ++f) {
        cost[f] = paceWeight * step(1, f).squaredNorm() + backward(1, step(1, f)) +
                  (f == lower ? 0.0 : costs.switchFoot);
    }
    // back[t][f]: the foot at t-1 on the cheapest path that has f at t.
    std::vector<std::array<std::uint8_t, 2>> back(n);
    for (std::size_t t = 2; t < n; ++t) {
        const std::array<Eigen::Vector3d, 2> before = {step(t - 1, 0), step(t - 1, 1)};
        std::array<double, 2> next{};
        for (int f = 0; f < 2; ++f) {
            const Eigen::Vector3d now = step(t, f);
            const double own = backward(t, now);
            next[f] = std::numeric_limits<double>::infinity();
            for (int g = 0; g < 2; ++g) {
                const double c = cost[g] + paceWeight * (now - before[g]).squaredNorm() + own +
                                 (f == g ? 0.0 : costs.switchFoot);
                if (c < next[f]) {
                    next[f] = c;
                    back[t][f] = static_cast<std::uint8_t>(g);
                }
            }
        }
        cost = next;
    }
    stance[n - 1] = cost[1] < cost[0] ? 1 : 0;
    for (std::size_t t = n - 1; t >= 2; --t) {
        stance[t - 1] = back[t][stance[t]];
    }
    stance[0] = stance[1];
    return stance;
}

} // namespace inertialab
