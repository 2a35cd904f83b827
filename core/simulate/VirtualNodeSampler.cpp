#include "core/simulate/VirtualNodeSampler.h"

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {

struct NodeState {
    Eigen::Quaterniond q[3];    ///< node -> earth at grid m-1, m, m+1
    Eigen::Vector3d p[3];       ///< mounting point at grid m-1, m, m+1
    std::size_t next = 0;       ///< next sample index
    std::int64_t windowEnd = 0; ///< grid index of the next sample's time
    Eigen::Vector3d rateSum = Eigen::Vector3d::Zero();
    Eigen::Vector3d forceSum = Eigen::Vector3d::Zero();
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

    std::int64_t lastGrid = 0;
    std::int64_t firstGrid = 0;
    std::int64_t perWindow = 0;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        out[n].reserve(nodes[n].samples);
        if (nodes[n].samples == 0) {
            continue;
        }
        const auto endGrid = static_cast<std::int64_t>(
            std::llround(nodes[n].clock.timeOf(nodes[n].samples - 1) * kGridHz));
        lastGrid = std::max(lastGrid, endGrid);
        perWindow = std::llround(kGridHz / nodes[n].clock.rateHz);
        const std::int64_t startGrid = std::llround(nodes[n].clock.timeOf(0) * kGridHz);
        firstGrid = std::min(firstGrid, startGrid - perWindow);
        state[n].windowEnd = startGrid;
    }
    const std::int64_t frameStep =
        frameRateHz > 0.0 ? std::llround(kGridHz / frameRateHz) : std::int64_t{0};

    auto evaluate = [&](std::int64_t m, int slot) {
        const double t = static_cast<double>(m) * h;
        const BodyPose pose = motion_.pose(t);
        const auto joints = model_.jointPositions(pose);
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            const NodeMount& mount = nodes[n].mount;
            state[n].q[slot] = pose[mount.segment] * mount.rotation;
            state[n].p[slot] = model_.pointPosition(pose, joints, mount.segment, mount.point);
        }
        if (frameStep > 0 && m >= 0 && m % frameStep == 0 && onFrame) {
            onFrame(t, pose);
        }
    };

    // Slots rotate: 0 = m-1, 1 = m, 2 = m+1.
    evaluate(firstGrid - 1, 0);
    evaluate(firstGrid, 1);
    const double perWindowD = static_cast<double>(perWindow);
    for (std::int64_t m = firstGrid; m <= lastGrid; ++m) {
        evaluate(m + 1, 2);
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            NodeState& s = state[n];
            if (s.next >= nodes[n].samples) {
                continue;
            }
            const std::int64_t begin = s.windowEnd - perWindow;
            if (m < begin) {
                continue;
            }
            // Rate over (m-1, m]: the node-frame rotation vector of the step, per second.
            if (m > begin) {
                Eigen::Quaterniond d = s.q[0].conjugate() * s.q[1];
                if (d.w() < 0.0) {
                    d.coeffs() = -d.coeffs(); // same rotation, the short way round
                }
                const Eigen::AngleAxisd step(d);
                s.rateSum += step.axis() * (step.angle() / h);
            }
            // Specific force at m, trapezoid weights over [begin, end].
            const Eigen::Vector3d a = (s.p[2] - 2.0 * s.p[1] + s.p[0]) / (h * h);
            const Eigen::Vector3d f = s.q[1].conjugate() * (a - gravity);
            const double w = (m == begin || m == s.windowEnd) ? 0.5 : 1.0;
            s.forceSum += w * f;
            if (m == s.windowEnd) {
                out[n].push_back({s.forceSum / perWindowD, s.rateSum / perWindowD});
                s.rateSum.setZero();
                // The next window starts at this grid point: carry its half weight over.
                s.forceSum = 0.5 * f;
                ++s.next;
                if (s.next < nodes[n].samples) {
                    s.windowEnd = std::llround(nodes[n].clock.timeOf(s.next) * kGridHz);
                    if (s.windowEnd - perWindow != m) {
                        // Clock error moved the window: start it afresh where it begins.
                        s.forceSum.setZero();
                    }
                }
            }
        }
        for (std::size_t n = 0; n < nodes.size(); ++n) {
            state[n].q[0] = state[n].q[1];
            state[n].q[1] = state[n].q[2];
            state[n].p[0] = state[n].p[1];
            state[n].p[1] = state[n].p[2];
        }
    }
    return out;
}

} // namespace inertialab
