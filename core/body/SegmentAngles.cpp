#include "core/body/SegmentAngles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertialab {
namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

std::vector<double> SegmentAngles::inclinationDeg(const std::vector<BodyPose>& poses,
                                                  const BodyModel& model, Segment s)
{
    const Eigen::Vector3d axis = model.axis(s).normalized();
    const double sign = axis.z() < 0 ? -1.0 : 1.0; // limbs hang: measured from down
    std::vector<double> out;
    out.reserve(poses.size());
    for (const BodyPose& p : poses) {
        const Eigen::Vector3d u = p[s] * axis;
        out.push_back(std::acos(std::clamp(sign * u.z(), -1.0, 1.0)) * kDegPerRad);
    }
    return out;
}

std::vector<double> SegmentAngles::differenceDeg(const std::vector<BodyPose>& a,
                                                 const std::vector<BodyPose>& b, Segment s)
{
    const std::size_t n = std::min(a.size(), b.size());
    std::vector<double> out;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.push_back(a[i][s].angularDistance(b[i][s]) * kDegPerRad);
    }
    return out;
}

} // namespace inertialab
