#include "core/analysis/RepetitionSegmenter.h"

namespace inertialab {

std::vector<RepetitionSegmenter::Repetition>
RepetitionSegmenter::propose(const std::vector<const std::vector<Eigen::Vector3d>*>& gyr,
                             double rateHz, std::optional<int> expected, const Params& params)
{
    RestPhases::Params rest;
    rest.minRestS = params.minRestS;
    rest.thresholdDegS = params.thresholdDegS;
    std::vector<Repetition> movements;
    for (const RestPhases::Phase& p : RestPhases::of(gyr, rateHz, rest)) {
        if (!p.rest) {
            movements.push_back({p.begin, p.end});
        }
    }
    // A movement at the very start or end is the recording cut, not a repetition.
    const std::size_t n = gyr.empty() ? 0 : gyr.front()->size();
    if (!movements.empty() && movements.front().begin == 0) {
        movements.erase(movements.begin());
    }
    if (!movements.empty() && movements.back().end >= n) {
        movements.pop_back();
    }
    if (!expected || *expected <= 0 || movements.size() <= static_cast<std::size_t>(*expected) ||
        movements.size() % static_cast<std::size_t>(*expected) != 0) {
        return movements;
    }
    const std::size_t per = movements.size() / static_cast<std::size_t>(*expected);
    std::vector<Repetition> joined;
    for (std::size_t i = 0; i < movements.size(); i += per) {
        joined.push_back({movements[i].begin, movements[i + per - 1].end});
    }
    return joined;
}

} // namespace inertialab
