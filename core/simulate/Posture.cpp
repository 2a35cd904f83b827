#include "core/simulate/Posture.h"

namespace inertialab {
namespace {

using Q = Eigen::Quaterniond;
using Eigen::AngleAxisd;
using Eigen::Vector3d;

Q rx(double a)
{
    return Q(AngleAxisd(a, Vector3d::UnitX()));
}
Q ry(double a)
{
    return Q(AngleAxisd(a, Vector3d::UnitY()));
}
Q rz(double a)
{
    return Q(AngleAxisd(a, Vector3d::UnitZ()));
}

} // namespace

BodyPose Posture::toPose() const
{
    const Posture& p = *this;
    BodyPose pose;
    pose.root = Vector3d(p[Dof::RootX], p[Dof::RootY], p[Dof::RootZ]);
    // Positive pitch about y tilts a +z axis towards +x (forward); limbs hang along -z, so
    // lifting them forward is a negative rotation about y.
    const Q pelvis = rz(p[Dof::Heading]) * ry(p[Dof::PelvisPitch]) * rx(p[Dof::PelvisRoll]);
    const Q trunk =
        pelvis * ry(p[Dof::TrunkFlex]) * rx(p[Dof::TrunkLateral]) * rz(p[Dof::TrunkTwist]);
    pose[Segment::Pelvis] = pelvis;
    pose[Segment::Trunk] = trunk;
    pose[Segment::Head] = trunk * ry(p[Dof::HeadFlex]);
    pose[Segment::RightUpperArm] =
        trunk * ry(-p[Dof::RShoulderFlex]) * rx(-p[Dof::RShoulderAbd]) * rz(p[Dof::RShoulderRot]);
    pose[Segment::RightLowerArm] = pose[Segment::RightUpperArm] * ry(-p[Dof::RElbowFlex]);
    pose[Segment::LeftUpperArm] =
        trunk * ry(-p[Dof::LShoulderFlex]) * rx(p[Dof::LShoulderAbd]) * rz(-p[Dof::LShoulderRot]);
    pose[Segment::LeftLowerArm] = pose[Segment::LeftUpperArm] * ry(-p[Dof::LElbowFlex]);
    // The palms face the thighs: flexion turns the fingers towards the midline (+y on the
    // right, -y on the left).
    pose[Segment::RightHand] = pose[Segment::RightLowerArm] * rx(p[Dof::RWristFlex]);
    pose[Segment::LeftHand] = pose[Segment::LeftLowerArm] * rx(-p[Dof::LWristFlex]);
    pose[Segment::RightThigh] =
        pelvis * ry(-p[Dof::RHipFlex]) * rx(-p[Dof::RHipAbd]) * rz(p[Dof::RHipRot]);
    pose[Segment::RightCalf] = pose[Segment::RightThigh] * ry(p[Dof::RKneeFlex]);
    pose[Segment::RightFoot] = pose[Segment::RightCalf] * ry(-p[Dof::RAnkleFlex]);
    pose[Segment::LeftThigh] =
        pelvis * ry(-p[Dof::LHipFlex]) * rx(p[Dof::LHipAbd]) * rz(-p[Dof::LHipRot]);
    pose[Segment::LeftCalf] = pose[Segment::LeftThigh] * ry(p[Dof::LKneeFlex]);
    pose[Segment::LeftFoot] = pose[Segment::LeftCalf] * ry(-p[Dof::LAnkleFlex]);
    return pose;
}

Posture Posture::plantedAt(const BodyModel& model, double x, double y, double floor) const
{
    Posture p = *this;
    p[Dof::RootX] = 0.0;
    p[Dof::RootY] = 0.0;
    p[Dof::RootZ] = 0.0;
    const auto joints = model.jointPositions(p.toPose());
    const Vector3d ankles =
        0.5 * (joints[index(Segment::RightFoot)] + joints[index(Segment::LeftFoot)]);
    p[Dof::RootX] = x - ankles.x();
    p[Dof::RootY] = y - ankles.y();
    p[Dof::RootZ] = floor + BodyModel::kAnkleHeight - ankles.z();
    return p;
}

Posture Posture::standing(const BodyModel& model, double x, double y, double heading)
{
    Posture p;
    p[Dof::Heading] = heading;
    return p.plantedAt(model, x, y);
}

} // namespace inertialab
