#include "core/body/FloorLevels.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

FloorLevels::FloorLevels(double ground, double tolerance)
    : levels_{ground}
    , tolerance_(tolerance)
{
}

double FloorLevels::landing(double height, double from, double travel)
{
    const double* nearest = nullptr;
    for (const double& level : levels_) {
        if (nearest == nullptr || std::abs(level - height) < std::abs(*nearest - height)) {
            nearest = &level;
        }
    }
    if (std::abs(*nearest - height) <= tolerance_ ||
        std::abs(height - from) < kMinStairSlope * travel) {
        return *nearest;
    }
    levels_.push_back(height);
    return height;
}

} // namespace inertialab
