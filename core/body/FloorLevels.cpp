#include "core/body/FloorLevels.h"

#include <cmath>

namespace inertialab {

FloorLevels::FloorLevels(double ground, double tolerance)
    : levels_{ground}
    , tolerance_(tolerance)
{
}

double FloorLevels::landing(double height)
{
    const double* nearest = nullptr;
    for (const double& level : levels_) {
        if (nearest == nullptr || std::abs(level - height) < std::abs(*nearest - height)) {
            nearest = &level;
        }
    }
    if (nearest != nullptr && std::abs(*nearest - height) <= tolerance_) {
        return *nearest;
    }
    levels_.push_back(height);
    return height;
}

} // namespace inertialab
