#include "core/simulate/VirtualNodeSampler.h"

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {

struct NodeState {
    Eigen::Quaterniond q[3];                                 ///< node -> earth at grid m-1, m, m+1
    Eigen::Vector3d p[3];                                    ///< mounting point at grid m-1, m, m+1
    Eigen::Vector3d previousForce = Eigen::Vector3d::Zero(); ///< specific force at grid m-1
    bool hasPreviousForce = false;
    std::size_t next = 0;     ///< sample being accumulated
    double windowBegin = 0.0; ///< s; samples cover (previous sample time, this sample's time]
    double windowEnd = 0.0;
    Eigen::Vector3d rateSum = Eigen::Vector3d::Zero();  ///< integral of rate over the window
    Eigen::Vector3d forceSum = Eigen::Vector3d::Zero(); ///< integral of specific force
};

} // namespace

VirtualNodeSampler::VirtualNodeSampler(const MotionSource& motion, const BodyModel& model)
    : motion_(motion)
    , model_(model)
{
}

std::vector<std::vector<IdealSample>> VirtualNodeSampler::sample(const std::vector<Node>& nodes,
                                                                 double frameRateHz,
                                                                 const FrameCallback& onFrame) const
{
    constexpr double h = 1.0 / kGridHz;
    const Eigen::Vector3d gravity(0.0, 0.0, -kGravity);
    std::vector<std::vector<IdealSample>> out(nodes.size());
    std::vector<NodeState> state(nodes.size());

    double earliest = 0.0;
    double latest = 0.0;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        out[n].reserve(nodes[n].samples);
        if (nodes[n].samples == 0) {
            continue;
        }
        state[n].windowEnd = nodes[n].clock.timeOf(0);
        state[n].windowBegin = state[n].windowEnd - 1.0 / nodes[n].clock.rateHz;
        earliest = std::min(earliest, state[n].windowBegin);
        latest = std::max(latest, nodes[n].clock.timeOf(nodes[n].samples - 1));
    }
    // One grid step of margin before the first window, for the first specific force.
    const auto firstGrid = static_cast<std::int64_t>(std::floor(earliest * kGridHz)) - 1;
    const auto lastGrid = static_cast<std::int64_t>(std::ceil(latest * kGridHz)) + 1;
    // Truth frames fall at k / frameRateHz exactly, on the grid or between its points (128 Hz
    // does not divide 1 kHz: rounding the step made a 125 Hz truth that claimed 128 Hz).
    std::int64_t nextFrame = 0;
    auto frameTime = [&](std::int64_t k) { return static_cast<double>(k) / frameRateHz; };

    auto evaluate = [&](std::int64_t m, int slot) {
        const double t = static_cast<double>(m) * h;
        const BodyPose pose = motion_.pose(t);
        const auto joints = model_.jointPositions(pose);
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            const NodeMount& mount = nodes[n].mount;
            state[n].q[slot] = pose[mount.segment] * mount.rotation;
            state[n].p[slot] = model_.pointPosition(pose, joints, mount.segment, mount.point);
        }
        while (frameRateHz > 0.0 && onFrame && frameTime(nextFrame) <= t + 0.5e-9) {
            const double tf = frameTime(nextFrame++);
            onFrame(tf, std::abs(tf - t) < 0.5e-9 ? pose : motion_.pose(tf));
        }
    };

    // Slots: 0 = grid m-1, 1 = m, 2 = m+1. Each step handles the interval (m-1, m]: the rate
    // over it is constant (the 1 ms rotation), the specific force the mean of its two ends; both
    // are integrated over the part of the interval inside each sample's window, so windows of
    // any length and phase (node clocks are not on the grid) get exact shares.
    evaluate(firstGrid - 1, 0);
    evaluate(firstGrid, 1);
    for (std::int64_t m = firstGrid; m <= lastGrid; ++m) {
        evaluate(m + 1, 2);
        const double lo = static_cast<double>(m - 1) * h;
        const double hi = static_cast<double>(m) * h;
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            NodeState& s = state[n];
            const Eigen::Vector3d a = (s.p[2] - 2.0 * s.p[1] + s.p[0]) / (h * h);
            const Eigen::Vector3d force = s.q[1].conjugate() * (a - gravity);
            if (s.hasPreviousForce && s.next < nodes[n].samples) {
                Eigen::Quaterniond d = s.q[0].conjugate() * s.q[1];
                if (d.w() < 0.0) {
                    d.coeffs() = -d.coeffs(); // same rotation, the short way round
                }
                const Eigen::AngleAxisd step(d);
                const Eigen::Vector3d rate = step.axis() * (step.angle() / h);
                const Eigen::Vector3d meanForce = 0.5 * (s.previousForce + force);
                while (s.next < nodes[n].samples) {
                    const double overlap = std::min(hi, s.windowEnd) - std::max(lo, s.windowBegin);
                    if (overlap > 0.0) {
                        s.rateSum += rate * overlap;
                        s.forceSum += meanForce * overlap;
                    }
                    if (s.windowEnd > hi) {
                        break; // the window goes on into the next interval
                    }
                    const double length = s.windowEnd - s.windowBegin;
                    out[n].push_back({s.forceSum / length, s.rateSum / length});
                    s.rateSum.setZero();
                    s.forceSum.setZero();
                    ++s.next;
                    s.windowBegin = s.windowEnd;
                    if (s.next < nodes[n].samples) {
                        s.windowEnd = nodes[n].clock.timeOf(s.next);
                    }
                }
            }
            s.previousForce = force;
            s.hasPreviousForce = true;
            s.q[0] = s.q[1];
            s.q[1] = s.q[2];
            s.p[0] = s.p[1];
            s.p[1] = s.p[2];
        }
    }
    return out;
}

} // namespace inertialab
