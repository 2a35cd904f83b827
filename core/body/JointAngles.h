#pragma once

#include "core/body/BodyPose.h"

#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

namespace inertialab {

/// The clinical joint angles InertiaLab reports (docs/body.md gives each convention).
enum class JointAngle : std::size_t {
    RightHipFlexion,
    RightHipAbduction,
    LeftHipFlexion,
    LeftHipAbduction,
    RightKneeFlexion,
    LeftKneeFlexion,
    RightElbowFlexion,
    LeftElbowFlexion,
    RightShoulderElevation,
    LeftShoulderElevation,
    TrunkInclination,
    TrunkLateralBend,
    RightAnkleDorsiflexion,
    LeftAnkleDorsiflexion,
    RightWristFlexion,
    LeftWristFlexion,
};
constexpr std::size_t kJointAngleCount = 16;

constexpr std::array<JointAngle, kJointAngleCount> kAllJointAngles = {
    JointAngle::RightHipFlexion,        JointAngle::RightHipAbduction,
    JointAngle::LeftHipFlexion,         JointAngle::LeftHipAbduction,
    JointAngle::RightKneeFlexion,       JointAngle::LeftKneeFlexion,
    JointAngle::RightElbowFlexion,      JointAngle::LeftElbowFlexion,
    JointAngle::RightShoulderElevation, JointAngle::LeftShoulderElevation,
    JointAngle::TrunkInclination,       JointAngle::TrunkLateralBend,
    JointAngle::RightAnkleDorsiflexion, JointAngle::LeftAnkleDorsiflexion,
    JointAngle::RightWristFlexion,      JointAngle::LeftWristFlexion};

/// File and JSON spelling, e.g. "right_knee_flexion".
std::string_view toKey(JointAngle angle);
/// The two segments whose orientations give the angle (proximal first): an angle means
/// something only where both are tracked.
std::pair<Segment, Segment> segmentsOf(JointAngle angle);

/// Every joint angle of one pose, degrees.
struct JointAngles {
    std::array<double, kJointAngleCount> deg{};

    double operator[](JointAngle a) const { return deg[static_cast<std::size_t>(a)]; }
    /// From the segment orientations alone (positions do not matter).
    static JointAngles of(const BodyPose& pose);
};

} // namespace inertialab
