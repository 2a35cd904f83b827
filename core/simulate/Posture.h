#pragma once

#include "core/body/BodyModel.h"
#include "core/body/BodyPose.h"

#include <array>
#include <cstddef>

namespace inertialab {

/// Degrees of freedom of the procedural body, angles in rad, positions in m. Flexion is positive
/// in the anatomical sense (hip flexion lifts the thigh forward, knee flexion folds the calf back).
enum class Dof : std::size_t {
    RootX,
    RootY,
    RootZ,
    Heading,
    PelvisPitch,
    PelvisRoll,
    TrunkFlex,
    TrunkLateral,
    TrunkTwist,
    HeadFlex,
    RShoulderFlex,
    RShoulderAbd,
    RShoulderRot,
    RElbowFlex,
    LShoulderFlex,
    LShoulderAbd,
    LShoulderRot,
    LElbowFlex,
    RHipFlex,
    RHipAbd,
    RHipRot,
    RKneeFlex,
    RAnkleFlex,
    LHipFlex,
    LHipAbd,
    LHipRot,
    LKneeFlex,
    LAnkleFlex,
    RWristFlex, ///< fingers towards the palm (+: the midline, as the palms face the thighs)
    LWristFlex,
};
constexpr std::size_t kDofCount = 30;

/// A body posture as joint angles: the values procedural motion interpolates between.
struct Posture {
    std::array<double, kDofCount> dof{};

    double operator[](Dof d) const { return dof[static_cast<std::size_t>(d)]; }
    double& operator[](Dof d) { return dof[static_cast<std::size_t>(d)]; }

    /// Segment orientations and root position (forward kinematics of the joint angles).
    BodyPose toPose() const;
    /// The same posture with the root moved so that the midpoint of the ankles stands at
    /// (x, y) at the model's ankle height above a floor at height `floor` (m): keeps the feet
    /// planted.
    Posture plantedAt(const BodyModel& model, double x, double y, double floor = 0.0) const;
    /// Neutral standing at (x, y) facing `heading` (rad).
    static Posture standing(const BodyModel& model, double x = 0.0, double y = 0.0,
                            double heading = 0.0);
};

} // namespace inertialab
