#include "core/body/MountingCorrection.h"

#include <numbers>

namespace inertialab {

Eigen::Quaterniond MountingCorrection::rotation() const
{
    constexpr double kRad = std::numbers::pi / 180.0;
    return Eigen::Quaterniond(Eigen::AngleAxisd(yawDeg * kRad, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitchDeg * kRad, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(rollDeg * kRad, Eigen::Vector3d::UnitX()));
}

} // namespace inertialab
