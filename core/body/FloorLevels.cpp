#include "core/body/FloorLevels.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

FloorLevels::FloorLevels(double ground, double tolerance)
    : levels_{ground}
    , tolerance_(tolerance)
{
}

double FloorLevels::landing(double height, double travel)
{
    const double* nearest = nullptr;
    for (const double& level : levels_) {
        if (nearest == nullptr || std::abs(level - height) < std::abs(*nearest - height)) {
            nearest = &level;
        }
    }
    const double off = std::abs(*nearest - height);
    if (off <= tolerance_ || off < kMinStairSlope * travel) {
        return *nearest;
    }
    levels_.push_back(height);
    return height;
}

double FloorLevels::lowest() const
{
    return *std::min_element(levels_.begin(), levels_.end());
}

} // namespace inertialab
