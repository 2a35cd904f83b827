#include "core/simulate/NodeMount.h"

#include "core/body/NodePlacement.h"

#include <numbers>

namespace inertialab {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

} // namespace

NodeMount NodeMount::strap(BodyLocation location, const BodyModel& model, std::mt19937_64& rng,
                           double backPitchDeg)
{
    NodeMount m;
    m.location = location;
    m.segment = NodePlacement::segmentOf(location);
    m.point = NodePlacement::mountPoint(location, model);
    // Node axes in the segment frame: x towards the proximal joint, z out of the skin.
    const Eigen::Quaterniond base = NodePlacement::nominalMount(location, model);
    std::uniform_real_distribution<double> yaw(-12.0, 12.0);
    std::uniform_real_distribution<double> tilt(-5.0, 5.0);
    double pitch = tilt(rng);
    if (location == BodyLocation::Back) {
        pitch += backPitchDeg;
    }
    // Drawn in this order (the order GCC happened to evaluate an earlier single expression
    // in), so that every compiler simulates the same sessions.
    const double rollDeg = tilt(rng);
    const double yawDeg = yaw(rng);
    const Eigen::Quaterniond perturb = Eigen::AngleAxisd(yawDeg * kDeg, Eigen::Vector3d::UnitZ()) *
                                       Eigen::AngleAxisd(pitch * kDeg, Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(rollDeg * kDeg, Eigen::Vector3d::UnitX());
    m.rotation = (base * perturb).normalized();
    return m;
}

} // namespace inertialab
