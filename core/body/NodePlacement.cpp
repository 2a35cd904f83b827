#include "core/body/NodePlacement.h"

namespace inertialab {

Segment NodePlacement::segmentOf(BodyLocation location)
{
    switch (location) {
    case BodyLocation::RightThigh: return Segment::RightThigh;
    case BodyLocation::RightUpperArm: return Segment::RightUpperArm;
    case BodyLocation::LeftLowerArm: return Segment::LeftLowerArm;
    case BodyLocation::LeftThigh: return Segment::LeftThigh;
    case BodyLocation::RightLowerArm: return Segment::RightLowerArm;
    case BodyLocation::Waist: return Segment::Pelvis;
    case BodyLocation::LeftUpperArm: return Segment::LeftUpperArm;
    case BodyLocation::RightCalf: return Segment::RightCalf;
    case BodyLocation::Back: return Segment::Trunk;
    case BodyLocation::LeftCalf: return Segment::LeftCalf;
    }
    return Segment::Pelvis;
}

Eigen::Vector3d NodePlacement::skinNormal(BodyLocation location)
{
    switch (location) {
    case BodyLocation::Waist:
    case BodyLocation::Back: return {-1, 0, 0}; // belt and between the shoulder blades
    case BodyLocation::RightUpperArm:
    case BodyLocation::RightLowerArm: return {0, -1, 0};
    case BodyLocation::LeftUpperArm:
    case BodyLocation::LeftLowerArm: return {0, 1, 0};
    case BodyLocation::RightThigh:
    case BodyLocation::LeftThigh:
    case BodyLocation::RightCalf:
    case BodyLocation::LeftCalf: return {1, 0, 0}; // front of the thigh, on the shin
    }
    return {1, 0, 0};
}

double NodePlacement::surfaceDepth(BodyLocation location)
{
    switch (location) {
    case BodyLocation::Waist: return 0.13;
    case BodyLocation::Back: return 0.11;
    case BodyLocation::RightUpperArm:
    case BodyLocation::LeftUpperArm: return 0.045;
    case BodyLocation::RightLowerArm:
    case BodyLocation::LeftLowerArm: return 0.035;
    case BodyLocation::RightThigh:
    case BodyLocation::LeftThigh: return 0.075;
    case BodyLocation::RightCalf:
    case BodyLocation::LeftCalf: return 0.05;
    }
    return 0.05;
}

Eigen::Vector3d NodePlacement::mountPoint(BodyLocation location, const BodyModel& model)
{
    return 0.5 * model.axis(segmentOf(location)) + surfaceDepth(location) * skinNormal(location);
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
