#include "core/analysis/RestPhases.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertialab {

std::vector<RestPhases::Phase>
RestPhases::of(const std::vector<const std::vector<Eigen::Vector3d>*>& gyr, double rateHz,
               const Params& params)
{
    std::size_t n = gyr.empty() ? 0 : gyr.front()->size();
    for (const auto* g : gyr) {
        n = std::min(n, g->size());
    }
    std::vector<Phase> out;
    if (n == 0) {
        return out;
    }
    const double limit = params.thresholdDegS * std::numbers::pi / 180.0;
    std::vector<bool> still(n, true);
    for (std::size_t i = 0; i < n; ++i) {
        for (const auto* g : gyr) {
            if ((*g)[i].norm() >= limit) {
                still[i] = false;
                break;
            }
        }
    }
    const auto minRest = static_cast<std::size_t>(std::ceil(params.minRestS * rateHz));
    auto push = [&out](std::size_t b, std::size_t e, bool rest) {
        if (!out.empty() && out.back().rest == rest) {
            out.back().end = e; // a too-short rest joins the motion around it
        } else {
            out.push_back({b, e, rest});
        }
    };
    std::size_t i = 0;
    while (i < n) {
        std::size_t j = i;
        while (j < n && still[j] == still[i]) {
            ++j;
        }
        push(i, j, still[i] && j - i >= minRest);
        i = j;
    }
    return out;
}

} // namespace inertialab
