#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace inertialab {

/// Where the whole body rests and where it moves, for the timeline: a sample rests when every
/// node turns slower than the threshold, and a rest counts when it lasts long enough (shorter
/// still moments inside a movement stay motion).
class RestPhases {
public:
    struct Params {
        double thresholdDegS = 10.0; ///< |w| of every node below this (zero error removed)
        double minRestS = 1.0;       ///< shorter runs of stillness are part of the motion
    };
    struct Phase {
        std::size_t begin = 0; ///< first sample
        std::size_t end = 0;   ///< one past the last
        bool rest = false;
    };

    /// `gyr`: per node, rad/s, synchronized (the same samples for every node); the phases
    /// cover [0, n) without gaps, alternating.
    static std::vector<Phase> of(const std::vector<const std::vector<Eigen::Vector3d>*>& gyr,
                                 double rateHz, const Params& params);
    static std::vector<Phase> of(const std::vector<const std::vector<Eigen::Vector3d>*>& gyr,
                                 double rateHz)
    {
        return of(gyr, rateHz, Params{});
    }
};

} // namespace inertialab
