#pragma once

#include "core/body/Segment.h"

#include <Eigen/Geometry>
#include <array>

namespace inertialab {

/// The body at one instant: the hip centre's position (m, earth frame: x forward at the start,
/// y left, z up) and every segment's orientation (segment frame -> earth frame). In the neutral
/// standing pose every segment frame equals the earth frame.
struct BodyPose {
    Eigen::Vector3d root = Eigen::Vector3d::Zero();
    std::array<Eigen::Quaterniond, kSegmentCount> orientation;

    BodyPose() { orientation.fill(Eigen::Quaterniond::Identity()); }
    const Eigen::Quaterniond& operator[](Segment s) const { return orientation[index(s)]; }
    Eigen::Quaterniond& operator[](Segment s) { return orientation[index(s)]; }
};

} // namespace inertialab
