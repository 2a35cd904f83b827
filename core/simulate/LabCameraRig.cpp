#include "core/simulate/LabCameraRig.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

std::vector<LabCamera> LabCameraRig::frontAndSide(const Eigen::Vector3d& hipMin,
                                                  const Eigen::Vector3d& hipMax, double aspect)
{
    constexpr double kViewAngleDeg = 45.0; // vertical
    constexpr double kHeight = 1.3;        // lens above the floor, m
    constexpr double kReach = 1.0;         // body around the hip centre, each way, m
    constexpr double kTall = 2.2;          // floor to above the head, m, kept in the picture
    const double halfV = std::tan(kViewAngleDeg * M_PI / 360.0);
    const double halfH = halfV * aspect;
    const Eigen::Vector3d centre = 0.5 * (hipMin + hipMax);
    // Distance at which a width w (horizontal) and kTall (vertical) both fit.
    const auto distanceFor = [&](double width) {
        return std::max(0.5 * width / halfH, 0.5 * kTall / halfV);
    };
    const double depth = hipMax.x() - hipMin.x() + 2 * kReach;
    const double across = hipMax.y() - hipMin.y() + 2 * kReach;

    LabCamera front;
    front.view = "front";
    front.viewAngleDeg = kViewAngleDeg;
    front.focalPoint = Eigen::Vector3d(centre.x(), centre.y(), 0.9);
    // Ahead of the farthest point the subject reaches, and far enough to see them all.
    front.position =
        Eigen::Vector3d(hipMax.x() + kReach + distanceFor(across), centre.y(), kHeight);

    LabCamera side;
    side.view = "side";
    side.viewAngleDeg = kViewAngleDeg;
    side.focalPoint = Eigen::Vector3d(centre.x(), centre.y(), 0.9);
    side.position = Eigen::Vector3d(centre.x(), hipMin.y() - kReach - distanceFor(depth), kHeight);
    return {front, side};
}

} // namespace inertialab
