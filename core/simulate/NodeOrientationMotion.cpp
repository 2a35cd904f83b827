#include "core/simulate/NodeOrientationMotion.h"

#include <algorithm>
#include <numbers>

namespace inertialab {

NodeOrientationMotion::NodeOrientationMotion(std::vector<Hold> holds, double turnSeconds)
    : holds_(std::move(holds))
    , turnSeconds_(turnSeconds)
{
}

double NodeOrientationMotion::duration() const
{
    double total = 0.0;
    for (const Hold& h : holds_) {
        total += h.seconds;
    }
    return total + turnSeconds_ * static_cast<double>(holds_.size() > 0 ? holds_.size() - 1 : 0);
}

BodyPose NodeOrientationMotion::pose(double t) const
{
    BodyPose pose;
    Eigen::Quaterniond q = holds_.front().orientation;
    double start = 0.0;
    for (std::size_t i = 0; i < holds_.size(); ++i) {
        const double holdEnd = start + holds_[i].seconds;
        q = holds_[i].orientation;
        if (t < holdEnd || i + 1 == holds_.size()) {
            break;
        }
        if (t < holdEnd + turnSeconds_) {
            double u = (t - holdEnd) / turnSeconds_;
            u = u * u * u * (10.0 + u * (-15.0 + 6.0 * u)); // minimum jerk
            q = holds_[i].orientation.slerp(u, holds_[i + 1].orientation);
            break;
        }
        start = holdEnd + turnSeconds_;
    }
    pose.orientation.fill(q);
    return pose;
}

std::vector<MotionPhase> NodeOrientationMotion::phases() const
{
    std::vector<MotionPhase> out;
    double start = 0.0;
    for (const Hold& hold : holds_) {
        out.push_back({hold.label, start, start + hold.seconds});
        start += hold.seconds + turnSeconds_;
    }
    return out;
}

NodeOrientationMotion NodeOrientationMotion::sixPoses(double holdSeconds, double turnSeconds)
{
    using Eigen::AngleAxisd;
    using Eigen::Vector3d;
    constexpr double kHalfPi = std::numbers::pi / 2.0;
    const auto q = [](const AngleAxisd& a) { return Eigen::Quaterniond(a); };
    return NodeOrientationMotion(
        {{q(AngleAxisd(0.0, Vector3d::UnitX())), holdSeconds, "z axis up"},
         {q(AngleAxisd(std::numbers::pi, Vector3d::UnitX())), holdSeconds, "z axis down"},
         {q(AngleAxisd(-kHalfPi, Vector3d::UnitY())), holdSeconds, "x axis up"},
         {q(AngleAxisd(kHalfPi, Vector3d::UnitY())), holdSeconds, "x axis down"},
         {q(AngleAxisd(kHalfPi, Vector3d::UnitX())), holdSeconds, "y axis up"},
         {q(AngleAxisd(-kHalfPi, Vector3d::UnitX())), holdSeconds, "y axis down"}},
        turnSeconds);
}

} // namespace inertialab
