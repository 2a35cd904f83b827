#pragma once

#include "core/body/BodyPose.h"
#include "core/body/JointAngles.h"

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace inertialab {

/// How the hip centre moves (docs/body.md).
enum class RootMotion {
    FixedHip,    ///< the thesis: the hip centre stays where it stood
    FootContact, ///< the stance foot stays planted, so walking moves forward and stairs go up
};

/// The moving body, one frame per synchronized sample: what the avatar, the plots and the
/// exports read. About 1000 bytes per frame (10 minutes at 50 Hz: 30 MB).
struct PoseTrack {
    double rateHz = 50.0;
    std::vector<BodyPose> poses; ///< segment orientations and the hip centre, earth frame
    std::vector<std::array<Eigen::Vector3d, kSegmentCount>> joints; ///< proximal joints, m
    std::vector<JointAngles> angles;
    /// The node id driving each segment; empty for a segment that follows its parent (head,
    /// feet and hands without nodes of their own, any other segment whose node the session
    /// lacks).
    std::array<std::optional<int>, kSegmentCount> driver{};

    std::size_t size() const { return poses.size(); }
    bool tracked(Segment s) const { return driver[index(s)].has_value(); }
};

} // namespace inertialab
