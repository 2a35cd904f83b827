#pragma once

#include <Eigen/Geometry>

namespace inertialab {

/// A user's correction of one node's mounting, in degrees: how much further the node is turned
/// on its segment than estimated, about the segment's x (roll), y (pitch) and z (yaw) axes.
/// Kept with the session's processing settings, never in the raw data.
struct MountingCorrection {
    double rollDeg = 0.0;
    double pitchDeg = 0.0;
    double yawDeg = 0.0;

    /// Rz(yaw) Ry(pitch) Rx(roll), in the segment frame.
    Eigen::Quaterniond rotation() const;
    bool isZero() const { return rollDeg == 0.0 && pitchDeg == 0.0 && yawDeg == 0.0; }
    bool operator==(const MountingCorrection&) const = default;
};

} // namespace inertialab
