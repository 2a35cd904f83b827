#include "core/body/JointAngles.h"

#include "core/body/MountingCalibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertialab {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
const Eigen::Vector3d kDown(0.0, 0.0, -1.0);

/// The angle between two unit vectors, degrees.
double between(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b)) * kDeg;
}

/// Hip flexion (thigh forward of the pelvis's frontal plane, +) and abduction (thigh away from
/// the midline, +) from the thigh's distal direction in the pelvis frame. `lateral` is the
/// pelvis's y direction that points away from the midline on this side (-1 right, +1 left).
void hip(const BodyPose& pose, Segment thigh, double lateral, double& flexion, double& abduction)
{
    const Eigen::Vector3d d = pose[Segment::Pelvis].conjugate() * (pose[thigh] * kDown);
    flexion = std::atan2(d.x(), -d.z()) * kDeg;
    abduction = std::atan2(lateral * d.y(), std::hypot(d.x(), d.z())) * kDeg;
}

} // namespace

std::string_view toKey(JointAngle angle)
{
    switch (angle) {
    case JointAngle::RightHipFlexion: return "right_hip_flexion";
    case JointAngle::RightHipAbduction: return "right_hip_abduction";
    case JointAngle::LeftHipFlexion: return "left_hip_flexion";
    case JointAngle::LeftHipAbduction: return "left_hip_abduction";
    case JointAngle::RightKneeFlexion: return "right_knee_flexion";
    case JointAngle::LeftKneeFlexion: return "left_knee_flexion";
    case JointAngle::RightElbowFlexion: return "right_elbow_flexion";
    case JointAngle::LeftElbowFlexion: return "left_elbow_flexion";
    case JointAngle::RightShoulderElevation: return "right_shoulder_elevation";
    case JointAngle::LeftShoulderElevation: return "left_shoulder_elevation";
    case JointAngle::TrunkInclination: return "trunk_inclination";
    case JointAngle::TrunkLateralBend: return "trunk_lateral_bend";
    case JointAngle::RightAnkleDorsiflexion: return "right_ankle_dorsiflexion";
    case JointAngle::LeftAnkleDorsiflexion: return "left_ankle_dorsiflexion";
    case JointAngle::RightWristFlexion: return "right_wrist_flexion";
    case JointAngle::LeftWristFlexion: return "left_wrist_flexion";
    }
    return "unknown";
}

std::pair<Segment, Segment> segmentsOf(JointAngle angle)
{
    switch (angle) {
    case JointAngle::RightHipFlexion:
    case JointAngle::RightHipAbduction: return {Segment::Pelvis, Segment::RightThigh};
    case JointAngle::LeftHipFlexion:
    case JointAngle::LeftHipAbduction: return {Segment::Pelvis, Segment::LeftThigh};
    case JointAngle::RightKneeFlexion: return {Segment::RightThigh, Segment::RightCalf};
    case JointAngle::LeftKneeFlexion: return {Segment::LeftThigh, Segment::LeftCalf};
    case JointAngle::RightElbowFlexion: return {Segment::RightUpperArm, Segment::RightLowerArm};
    case JointAngle::LeftElbowFlexion: return {Segment::LeftUpperArm, Segment::LeftLowerArm};
    case JointAngle::RightShoulderElevation: return {Segment::Trunk, Segment::RightUpperArm};
    case JointAngle::LeftShoulderElevation: return {Segment::Trunk, Segment::LeftUpperArm};
    case JointAngle::TrunkInclination:
    case JointAngle::TrunkLateralBend: return {Segment::Pelvis, Segment::Trunk};
    case JointAngle::RightAnkleDorsiflexion: return {Segment::RightCalf, Segment::RightFoot};
    case JointAngle::LeftAnkleDorsiflexion: return {Segment::LeftCalf, Segment::LeftFoot};
    case JointAngle::RightWristFlexion: return {Segment::RightLowerArm, Segment::RightHand};
    case JointAngle::LeftWristFlexion: return {Segment::LeftLowerArm, Segment::LeftHand};
    }
    return {Segment::Pelvis, Segment::Pelvis};
}

JointAngles JointAngles::of(const BodyPose& pose)
{
    JointAngles a;
    auto set = [&a](JointAngle j, double v) { a.deg[static_cast<std::size_t>(j)] = v; };
    auto distal = [&pose](Segment s) -> Eigen::Vector3d { return pose[s] * kDown; };
    double flexion = 0;
    double abduction = 0;
    hip(pose, Segment::RightThigh, -1.0, flexion, abduction);
    set(JointAngle::RightHipFlexion, flexion);
    set(JointAngle::RightHipAbduction, abduction);
    hip(pose, Segment::LeftThigh, 1.0, flexion, abduction);
    set(JointAngle::LeftHipFlexion, flexion);
    set(JointAngle::LeftHipAbduction, abduction);
    // Hinges: the angle between the long axes, 0 straight.
    set(JointAngle::RightKneeFlexion,
        between(distal(Segment::RightThigh), distal(Segment::RightCalf)));
    set(JointAngle::LeftKneeFlexion,
        between(distal(Segment::LeftThigh), distal(Segment::LeftCalf)));
    set(JointAngle::RightElbowFlexion,
        between(distal(Segment::RightUpperArm), distal(Segment::RightLowerArm)));
    set(JointAngle::LeftElbowFlexion,
        between(distal(Segment::LeftUpperArm), distal(Segment::LeftLowerArm)));
    // Elevation in any plane: the upper arm against the trunk's downward axis.
    set(JointAngle::RightShoulderElevation,
        between(distal(Segment::RightUpperArm), distal(Segment::Trunk)));
    set(JointAngle::LeftShoulderElevation,
        between(distal(Segment::LeftUpperArm), distal(Segment::Trunk)));
    // The trunk's long axis against the vertical, seen in the pelvis's heading frame: forward
    // (+) and to the right (+).
    const Eigen::Vector3d up = MountingCalibration::headingOf(pose[Segment::Pelvis]).conjugate() *
                               (pose[Segment::Trunk] * -kDown);
    set(JointAngle::TrunkInclination, std::atan2(up.x(), up.z()) * kDeg);
    set(JointAngle::TrunkLateralBend, std::atan2(-up.y(), std::hypot(up.x(), up.z())) * kDeg);
    // The foot's forward axis in the shank's frame, in its sagittal plane: toes towards the
    // shin (+, dorsiflexion) or away (-, plantarflexion); 0 standing, foot flat.
    auto ankle = [&pose](Segment calf, Segment foot) {
        const Eigen::Vector3d f = pose[calf].conjugate() * (pose[foot] * Eigen::Vector3d::UnitX());
        return std::atan2(f.z(), f.x()) * kDeg;
    };
    set(JointAngle::RightAnkleDorsiflexion, ankle(Segment::RightCalf, Segment::RightFoot));
    set(JointAngle::LeftAnkleDorsiflexion, ankle(Segment::LeftCalf, Segment::LeftFoot));
    // The fingers' direction in the forearm's frame, in the plane of the palm's normal: towards
    // the palm (+, flexion) or the back of the hand (-, extension); 0 in line. The palms face
    // the thighs in the neutral pose, so the palm's side is +y on the right, -y on the left.
    auto wrist = [&pose](Segment forearm, Segment hand, double palm) {
        const Eigen::Vector3d d = pose[forearm].conjugate() * (pose[hand] * kDown);
        return std::atan2(palm * d.y(), -d.z()) * kDeg;
    };
    set(JointAngle::RightWristFlexion, wrist(Segment::RightLowerArm, Segment::RightHand, 1.0));
    set(JointAngle::LeftWristFlexion, wrist(Segment::LeftLowerArm, Segment::LeftHand, -1.0));
    return a;
}

} // namespace inertialab
