#include "core/body/BodyModel.h"

namespace inertialab {

BodyModel::BodyModel(const SegmentLengths& l)
    : lengths_(l)
{
    using V = Eigen::Vector3d;
    auto set = [this](Segment s, std::optional<Segment> parent, const V& joint, const V& axis) {
        parent_[index(s)] = parent;
        jointInParent_[index(s)] = joint;
        axis_[index(s)] = axis;
    };
    const double halfHip = 0.5 * l.hipWidth;
    const double halfShoulder = 0.5 * l.shoulderWidth;
    // The pelvis runs from the hip centre (point 14) up to the waist (point 13).
    set(Segment::Pelvis, std::nullopt, V::Zero(), V(0, 0, l.hipHeight));
    set(Segment::Trunk, Segment::Pelvis, V(0, 0, l.hipHeight), V(0, 0, l.trunk));
    set(Segment::Head, Segment::Trunk, V(0, 0, l.trunk), V(0, 0, kHeadLength));
    set(Segment::RightUpperArm, Segment::Trunk, V(0, -halfShoulder, l.trunk),
        V(0, 0, -l.rightUpperArm));
    set(Segment::RightLowerArm, Segment::RightUpperArm, V(0, 0, -l.rightUpperArm),
        V(0, 0, -l.rightLowerArm));
    set(Segment::LeftUpperArm, Segment::Trunk, V(0, halfShoulder, l.trunk),
        V(0, 0, -l.leftUpperArm));
    set(Segment::LeftLowerArm, Segment::LeftUpperArm, V(0, 0, -l.leftUpperArm),
        V(0, 0, -l.leftLowerArm));
    set(Segment::RightThigh, Segment::Pelvis, V(0, -halfHip, 0), V(0, 0, -l.rightThigh));
    set(Segment::RightCalf, Segment::RightThigh, V(0, 0, -l.rightThigh), V(0, 0, -l.rightCalf));
    set(Segment::RightFoot, Segment::RightCalf, V(0, 0, -l.rightCalf),
        V(kFootLength, 0, -kAnkleHeight));
    set(Segment::LeftThigh, Segment::Pelvis, V(0, halfHip, 0), V(0, 0, -l.leftThigh));
    set(Segment::LeftCalf, Segment::LeftThigh, V(0, 0, -l.leftThigh), V(0, 0, -l.leftCalf));
    set(Segment::LeftFoot, Segment::LeftCalf, V(0, 0, -l.leftCalf),
        V(kFootLength, 0, -kAnkleHeight));
    // Hands hang on from the wrists, palms towards the thighs.
    set(Segment::RightHand, Segment::RightLowerArm, V(0, 0, -l.rightLowerArm),
        V(0, 0, -l.rightHand));
    set(Segment::LeftHand, Segment::LeftLowerArm, V(0, 0, -l.leftLowerArm), V(0, 0, -l.leftHand));

    points_ = {{"hip_centre", Segment::Pelvis, V::Zero()},
               {"waist", Segment::Trunk, V::Zero()},
               {"neck", Segment::Head, V::Zero()},
               {"head_top", Segment::Head, axis(Segment::Head)},
               {"right_shoulder", Segment::RightUpperArm, V::Zero()},
               {"right_elbow", Segment::RightLowerArm, V::Zero()},
               {"right_wrist", Segment::RightLowerArm, axis(Segment::RightLowerArm)},
               {"left_shoulder", Segment::LeftUpperArm, V::Zero()},
               {"left_elbow", Segment::LeftLowerArm, V::Zero()},
               {"left_wrist", Segment::LeftLowerArm, axis(Segment::LeftLowerArm)},
               {"right_hip", Segment::RightThigh, V::Zero()},
               {"right_knee", Segment::RightCalf, V::Zero()},
               {"right_ankle", Segment::RightFoot, V::Zero()},
               {"right_toe", Segment::RightFoot, axis(Segment::RightFoot)},
               {"left_hip", Segment::LeftThigh, V::Zero()},
               {"left_knee", Segment::LeftCalf, V::Zero()},
               {"left_ankle", Segment::LeftFoot, V::Zero()},
               {"left_toe", Segment::LeftFoot, axis(Segment::LeftFoot)},
               {"right_fingertips", Segment::RightHand, axis(Segment::RightHand)},
               {"left_fingertips", Segment::LeftHand, axis(Segment::LeftHand)}};
}

double BodyModel::standingHipHeight() const
{
    return lengths_.rightThigh + lengths_.rightCalf + kAnkleHeight;
}

std::array<Eigen::Vector3d, kSegmentCount> BodyModel::jointPositions(const BodyPose& pose) const
{
    std::array<Eigen::Vector3d, kSegmentCount> joints;
    // kAllSegments lists every parent before its children.
    for (Segment s : kAllSegments) {
        const auto p = parent_[index(s)];
        joints[index(s)] =
            p ? Eigen::Vector3d(joints[index(*p)] + pose[*p] * jointInParent_[index(s)])
              : pose.root;
    }
    return joints;
}

Eigen::Vector3d BodyModel::pointPosition(const BodyPose& pose,
                                         const std::array<Eigen::Vector3d, kSegmentCount>& joints,
                                         Segment s, const Eigen::Vector3d& local) const
{
    return joints[index(s)] + pose[s] * local;
}

} // namespace inertialab
