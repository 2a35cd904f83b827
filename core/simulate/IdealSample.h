#pragma once

#include <Eigen/Core>

namespace inertialab {

/// What a perfect node measures over one sampling interval, in its own frame: the mean specific
/// force (m/s^2, R^T (a - g), reads +9.81 upwards at rest) and mean angular rate (rad/s).
struct IdealSample {
    Eigen::Vector3d specificForce = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularRate = Eigen::Vector3d::Zero();
};

} // namespace inertialab
