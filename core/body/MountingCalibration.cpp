#include "core/body/MountingCalibration.h"

#include "core/body/NodePlacement.h"

#include <cmath>

namespace inertialab {

Eigen::Quaterniond MountingCalibration::fromStanding(BodyLocation location,
                                                     const Eigen::Vector3d& gravityInNode,
                                                     const BodyModel& model)
{
    Eigen::Quaterniond nominal = NodePlacement::nominalMount(location, model);
    if (!gravityInNode.allFinite() || gravityInNode.norm() < 1e-9) {
        return nominal;
    }
    // Where the nominal strap expects "up" in the node frame, and where the node saw it.
    const Eigen::Vector3d expected = nominal.conjugate() * Eigen::Vector3d::UnitZ();
    const Eigen::Quaterniond tilt =
        Eigen::Quaterniond::FromTwoVectors(expected, gravityInNode.normalized());
    return (nominal * tilt.conjugate()).normalized();
}

Eigen::Quaterniond MountingCalibration::headingOf(const Eigen::Quaterniond& q)
{
    const double norm = std::hypot(q.w(), q.z());
    if (norm < 1e-12) {
        return Eigen::Quaterniond::Identity(); // turned upside down: no heading to speak of
    }
    return {q.w() / norm, 0.0, 0.0, q.z() / norm};
}

Eigen::Quaterniond MountingCalibration::headingAlignment(const Eigen::Quaterniond& nodeAtStanding,
                                                         const Eigen::Quaterniond& mount)
{
    return headingOf(nodeAtStanding * mount.conjugate()).conjugate();
}

} // namespace inertialab
