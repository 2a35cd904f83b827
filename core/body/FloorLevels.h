#pragma once

#include <vector>

namespace inertialab {

/// The heights the feet have stood at (docs/body.md, "Root motion"). A foot that comes down
/// within `tolerance` of a level already stood on is taken to be on it, so that the estimated
/// legs' small errors at every step do not add up into a floor that climbs or sinks while
/// walking on the level; a foot farther from every level (a stair) starts a new one.
class FloorLevels {
public:
    /// Half of the lowest stair riser building codes allow (about 0.1 m), m.
    static constexpr double kTolerance = 0.05;

    explicit FloorLevels(double ground, double tolerance = kTolerance);

    /// The level a foot that comes down at `height` stands on: the nearest known level within
    /// the tolerance, or `height` itself, which becomes a new level.
    double landing(double height);

    const std::vector<double>& levels() const { return levels_; }

private:
    std::vector<double> levels_;
    double tolerance_;
};

} // namespace inertialab
