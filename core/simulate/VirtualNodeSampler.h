#pragma once

#include "core/body/BodyModel.h"
#include "core/simulate/IdealSample.h"
#include "core/simulate/MotionSource.h"
#include "core/simulate/NodeClock.h"
#include "core/simulate/NodeMount.h"

#include <functional>
#include <vector>

namespace inertialab {

/// Perfect node readings from a motion, computed the way the physics happens rather than from
/// 50 Hz data: the body is evaluated on a 1 kHz grid; angular rate over each 1 ms step comes from
/// the relative rotation of the node frame (2 log(q0^-1 q1) / h), specific force at each grid
/// point from the second difference of the mounting point's position, R^T (a - g); each 50 Hz
/// sample is the mean over its interval since the previous sample, (t_(k-1), t_k] (the first
/// over one nominal period), as the node's analogue filter and ADC integrate. Windows need not
/// sit on the grid: each 1 ms step contributes the part of it inside the window.
class VirtualNodeSampler {
public:
    static constexpr double kGridHz = 1000.0;
    static constexpr double kGravity = 9.80665; ///< m/s^2, along -z in the earth frame

    struct Node {
        NodeMount mount;
        NodeClock clock;
        std::size_t samples = 0;
    };

    /// Called for every ground-truth frame: session time (s) and the pose at it.
    using FrameCallback = std::function<void(double, const BodyPose&)>;

    VirtualNodeSampler(const MotionSource& motion, const BodyModel& model);

    /// Ideal samples per node (same order as `nodes`). `frameRateHz` > 0 calls onFrame at that
    /// rate from t = 0 while sweeping, at any rate (frames between grid points are evaluated
    /// there).
    std::vector<std::vector<IdealSample>> sample(const std::vector<Node>& nodes,
                                                 double frameRateHz = 0.0,
                                                 const FrameCallback& onFrame = {}) const;

private:
    const MotionSource& motion_;
    const BodyModel& model_;
};

} // namespace inertialab
