#pragma once

#include "core/simulate/MotionSource.h"

#include <Eigen/Geometry>
#include <vector>

namespace inertialab {

/// A single rigid body turned through a list of still orientations about a fixed point, with
/// minimum-jerk slerps between them: a node on the lab table during calibration (every segment
/// carries the same orientation; mount nodes on the pelvis at the origin).
class NodeOrientationMotion : public MotionSource {
public:
    struct Hold {
        Eigen::Quaterniond orientation; ///< node -> earth
        double seconds = 0.0;
        std::string label;
    };

    NodeOrientationMotion(std::vector<Hold> holds, double turnSeconds);

    double duration() const override;
    BodyPose pose(double t) const override;
    std::vector<MotionPhase> phases() const override;
    std::string description() const override { return "node on the calibration table"; }

    /// The thesis's calibration (5.1): z up, z down, x up, x down, y up, y down, each held
    /// `holdSeconds` (20 s in the thesis), turned over in `turnSeconds`.
    static NodeOrientationMotion sixPoses(double holdSeconds = 20.0, double turnSeconds = 3.0);

private:
    std::vector<Hold> holds_;
    double turnSeconds_;
};

} // namespace inertialab
