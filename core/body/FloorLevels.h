#pragma once

#include <vector>

namespace inertialab {

/// The heights the feet have stood at (docs/body.md, "Root motion"). A foot that comes down
/// within `tolerance` of a level already stood on is taken to be on it, so that the estimated
/// legs' small errors at every step do not add up into a floor that climbs or sinks while
/// walking on the level. A foot farther from every level starts a new one only where it has
/// come down as steeply as on a stair or a stool; a step that rises or falls less for the
/// way it went is on the nearest level (else errors of a few cm a step chain new levels one
/// under the other, and a 10-minute walk sinks by metres).
class FloorLevels {
public:
    /// Half of the lowest stair riser building codes allow (about 0.1 m), m.
    static constexpr double kTolerance = 0.05;

    /// The least rise (or fall) per metre of horizontal way for a new level: stairs rise
    /// 0.5-0.8 m per m (building codes: risers 0.10-0.20 m over treads 0.22-0.35 m), a step
    /// onto a stool more; ramps rise at most 1:12 and are walked as a floor.
    static constexpr double kMinStairSlope = 0.3;

    explicit FloorLevels(double ground, double tolerance = kTolerance);

    /// The level a foot that comes down at `height`, `travel` m (horizontally) from where it
    /// last stood on the level `from`, stands on: the nearest known level within the
    /// tolerance; else `height` itself as a new level when it rose or fell from `from` by at
    /// least kMinStairSlope x travel (a stair: step over step, each foot goes two treads and
    /// two risers); else the nearest level.
    double landing(double height, double from, double travel);

    const std::vector<double>& levels() const { return levels_; }

private:
    std::vector<double> levels_;
    double tolerance_;
};

} // namespace inertialab
