#pragma once

#include "core/body/SessionPose.h"
#include "core/pipeline/ProcessedSession.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace inertialab {

/// Files for OpenSim's OpenSense (docs/exports.md).
class OpenSimExport {
public:
    /// The body of OpenSim's full-body model (Rajagopal et al. 2016) a segment's IMU is placed
    /// on, named as OpenSense names IMUs (`<body>_imu`): "pelvis_imu", "femur_r_imu"... None for
    /// the head, which that model's torso carries.
    static std::optional<std::string_view> imuName(Segment segment);

    /// Every node's orientation (its sensor frame to the earth frame, heading-aligned as the
    /// body is: the segment's orientation times the node's mount) as the quaternion table
    /// OpenSense's IMU placer and IMU inverse kinematics read: DataRate, DataType=Quaternion,
    /// version, OpenSimVersion, endheader, then `time` and one "w,x,y,z" cell per IMU, tab
    /// separated. The earth frame is z up: OpenSense's sensor_to_opensim_rotations -pi/2 0 0
    /// turns it to OpenSim's y up. Throws Error with a sentence when no node is on a body the
    /// model has, or the range is not inside the session.
    static std::string imuOrientations(const ProcessedSession& session, const SessionPose& pose,
                                       const std::optional<std::pair<double, double>>& rangeS);
};

} // namespace inertialab
