#include "core/simulate/NodeMount.h"

#include <numbers>

namespace inertialab {
namespace {

using Eigen::Vector3d;
constexpr double kDeg = std::numbers::pi / 180.0;

struct Strap {
    Vector3d outward;    ///< skin normal, segment frame
    double surfaceDepth; ///< segment axis to skin, m
};

Strap strapOf(BodyLocation location)
{
    switch (location) {
    case BodyLocation::Waist: return {Vector3d(-1, 0, 0), 0.13}; // belt, at the back
    case BodyLocation::Back: return {Vector3d(-1, 0, 0), 0.11};  // between the shoulder blades
    case BodyLocation::RightUpperArm: return {Vector3d(0, -1, 0), 0.045};
    case BodyLocation::LeftUpperArm: return {Vector3d(0, 1, 0), 0.045};
    case BodyLocation::RightLowerArm: return {Vector3d(0, -1, 0), 0.035};
    case BodyLocation::LeftLowerArm: return {Vector3d(0, 1, 0), 0.035};
    case BodyLocation::RightThigh:
    case BodyLocation::LeftThigh: return {Vector3d(1, 0, 0), 0.075}; // front of the thigh
    case BodyLocation::RightCalf:
    case BodyLocation::LeftCalf: return {Vector3d(1, 0, 0), 0.05}; // on the shin
    }
    return {Vector3d(1, 0, 0), 0.05};
}

} // namespace

Segment NodeMount::segmentOf(BodyLocation location)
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

NodeMount NodeMount::strap(BodyLocation location, const BodyModel& model, std::mt19937_64& rng,
                           double backPitchDeg)
{
    NodeMount m;
    m.location = location;
    m.segment = segmentOf(location);
    const Strap s = strapOf(location);
    const Vector3d& axis = model.axis(m.segment);
    m.point = 0.5 * axis + s.surfaceDepth * s.outward;

    // Node axes in the segment frame: x towards the proximal joint, z out of the skin.
    const Vector3d x = -axis.normalized();
    const Vector3d z = s.outward;
    const Vector3d y = z.cross(x);
    Eigen::Matrix3d base;
    base << x, y, z;
    std::uniform_real_distribution<double> yaw(-12.0, 12.0);
    std::uniform_real_distribution<double> tilt(-5.0, 5.0);
    double pitch = tilt(rng);
    if (location == BodyLocation::Back) {
        pitch += backPitchDeg;
    }
    const Eigen::Quaterniond perturb = Eigen::AngleAxisd(yaw(rng) * kDeg, Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(pitch * kDeg, Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(tilt(rng) * kDeg, Vector3d::UnitX());
    m.rotation = (Eigen::Quaterniond(base) * perturb).normalized();
    return m;
}

} // namespace inertialab
