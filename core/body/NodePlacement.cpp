#include "core/body/NodePlacement.h"

namespace inertialab {

Segment NodePlacement::segmentOf(BodyLocation location)
{
    switch (location) {
    case BodyLocation::RightThigh: return Segment::RightThigh;
    case BodyLocation::RightUpperArm: return Segment::RightUpperArm;
    case BodyLocation::LeftLowerArm:
    case BodyLocation::LeftWrist: return Segment::LeftLowerArm;
    case BodyLocation::LeftThigh: return Segment::LeftThigh;
    case BodyLocation::RightLowerArm:
    case BodyLocation::RightWrist: return Segment::RightLowerArm;
    case BodyLocation::Waist:
    case BodyLocation::Pelvis: return Segment::Pelvis;
    case BodyLocation::LeftUpperArm: return Segment::LeftUpperArm;
    case BodyLocation::RightCalf: return Segment::RightCalf;
    case BodyLocation::Back:
    case BodyLocation::Sternum: return Segment::Trunk;
    case BodyLocation::LeftCalf: return Segment::LeftCalf;
    case BodyLocation::Head: return Segment::Head;
    case BodyLocation::RightFoot: return Segment::RightFoot;
    case BodyLocation::LeftFoot: return Segment::LeftFoot;
    case BodyLocation::RightHand: return Segment::RightHand;
    case BodyLocation::LeftHand: return Segment::LeftHand;
    }
    return Segment::Pelvis;
}

Eigen::Vector3d NodePlacement::skinNormal(BodyLocation location)
{
    switch (location) {
    case BodyLocation::Waist:
    case BodyLocation::Pelvis:
    case BodyLocation::Back: return {-1, 0, 0}; // belt, sacrum, between the shoulder blades
    case BodyLocation::RightUpperArm:
    case BodyLocation::RightLowerArm:
    case BodyLocation::RightWrist:
    case BodyLocation::RightHand: return {0, -1, 0}; // a watch's place, palm to the thigh
    case BodyLocation::LeftUpperArm:
    case BodyLocation::LeftLowerArm:
    case BodyLocation::LeftWrist:
    case BodyLocation::LeftHand: return {0, 1, 0};
    case BodyLocation::RightThigh:
    case BodyLocation::LeftThigh:
    case BodyLocation::RightCalf:
    case BodyLocation::LeftCalf:
    case BodyLocation::Head:
    case BodyLocation::Sternum: return {1, 0, 0}; // thigh, shin, forehead, breastbone
    case BodyLocation::RightFoot:
    case BodyLocation::LeftFoot:
        // The instep, square to the ankle-to-toe axis (BodyModel: 0.20 m forward, 0.08 down).
        return Eigen::Vector3d(BodyModel::kAnkleHeight, 0, BodyModel::kFootLength).normalized();
    }
    return {1, 0, 0};
}

double NodePlacement::surfaceDepth(BodyLocation location)
{
    switch (location) {
    case BodyLocation::Waist: return 0.13;
    case BodyLocation::Pelvis:
    case BodyLocation::Back: return 0.11;
    case BodyLocation::Sternum: return 0.10;
    case BodyLocation::Head: return 0.09;
    case BodyLocation::RightUpperArm:
    case BodyLocation::LeftUpperArm: return 0.045;
    case BodyLocation::RightLowerArm:
    case BodyLocation::LeftLowerArm: return 0.035;
    case BodyLocation::RightWrist:
    case BodyLocation::LeftWrist: return 0.025;
    case BodyLocation::RightHand:
    case BodyLocation::LeftHand: return 0.015; // half the hand's thickness
    case BodyLocation::RightThigh:
    case BodyLocation::LeftThigh: return 0.075;
    case BodyLocation::RightCalf:
    case BodyLocation::LeftCalf: return 0.05;
    case BodyLocation::RightFoot:
    case BodyLocation::LeftFoot: return 0.03;
    }
    return 0.05;
}

double NodePlacement::alongSegment(BodyLocation location)
{
    switch (location) {
    case BodyLocation::Sternum: return 0.8; // upper chest
    case BodyLocation::Head: return 0.6;    // forehead
    case BodyLocation::RightWrist:
    case BodyLocation::LeftWrist: return 0.9;
    case BodyLocation::RightFoot:
    case BodyLocation::LeftFoot: return 0.4; // the instep, behind the toes' bend
    case BodyLocation::RightHand:
    case BodyLocation::LeftHand: return 0.3; // over the metacarpals
    default: return 0.5;
    }
}

Eigen::Vector3d NodePlacement::mountPoint(BodyLocation location, const BodyModel& model)
{
    return alongSegment(location) * model.axis(segmentOf(location)) +
           surfaceDepth(location) * skinNormal(location);
}

Eigen::Quaterniond NodePlacement::nominalMount(BodyLocation location, const BodyModel& model)
{
    const Eigen::Vector3d x = -model.axis(segmentOf(location)).normalized();
    const Eigen::Vector3d z = skinNormal(location);
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Matrix3d axes;
    axes << x, y, z;
    return Eigen::Quaterniond(axes).normalized();
}

} // namespace inertialab
