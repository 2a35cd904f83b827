#pragma once

#include "core/analysis/RestPhases.h"

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace inertialab {

/// Proposes one interval per ADL repetition from the rests between them (the protocol's 5 s
/// standing still, thesis 5.4), for the user to accept as annotations. Whole-body rests of at
/// least `minRestS` split the recording into movements; the lead-in and the final stillness are
/// left out. Some ADLs hold still within a repetition as long as between them (standing on
/// the stool, on the landing; standing up before lying down again): when the movements are a
/// whole multiple of the expected repetitions, consecutive ones are joined into repetitions.
class RepetitionSegmenter {
public:
    struct Params {
        double minRestS = 3.0;       ///< a rest this long ends a movement, s
        double thresholdDegS = 10.0; ///< RestPhases' stillness threshold
    };
    struct Repetition {
        std::size_t begin = 0; ///< first moving sample
        std::size_t end = 0;   ///< one past the last
    };

    /// `gyr`: per node, rad/s, synchronized. `expected`: the protocol's repetitions, when known.
    static std::vector<Repetition>
    propose(const std::vector<const std::vector<Eigen::Vector3d>*>& gyr, double rateHz,
            std::optional<int> expected, const Params& params);
    static std::vector<Repetition>
    propose(const std::vector<const std::vector<Eigen::Vector3d>*>& gyr, double rateHz,
            std::optional<int> expected)
    {
        return propose(gyr, rateHz, expected, Params{});
    }
};

} // namespace inertialab
