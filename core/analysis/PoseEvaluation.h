#pragma once

#include "core/body/JointAngles.h"
#include "core/body/SessionPose.h"

#include <filesystem>
#include <vector>

namespace inertialab {

struct SegmentPoseScore {
    Segment segment = Segment::Pelvis;
    bool tracked = false;            ///< driven by a node (else it follows its parent)
    double orientationRmseDeg = 0.0; ///< total rotation between estimate and truth
    double inclinationRmseDeg = 0.0; ///< BROAD's inclination part
};

struct JointAngleScore {
    JointAngle angle = JointAngle::RightHipFlexion;
    double rmseDeg = 0.0;
};

struct PoseScores {
    std::vector<SegmentPoseScore> segments; ///< the ten tracked ones first, in kAllSegments order
    std::vector<JointAngleScore> joints;    ///< every JointAngle
    double meanJointAngleRmseDeg = 0.0;
    std::size_t frames = 0;
};

/// A simulated session through the whole workbench pipeline (synchronization, an estimator,
/// mounts from standing, BodyTracker), scored against the simulator's truth: each segment's
/// orientation and each joint angle computed from the true pose in the same way
/// (docs/body.md).
class PoseEvaluation {
public:
    static PoseScores evaluate(const std::filesystem::path& sessionFolder,
                               const SessionPoseOptions& options);
};

} // namespace inertialab
