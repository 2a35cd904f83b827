#pragma once

#include "core/body/BodyTracker.h"
#include "core/orientation/SessionOrientation.h"
#include "core/session/SessionManifest.h"
#include "core/sync/SessionSynchronizer.h"

#include <map>
#include <string>
#include <vector>

namespace inertialab {

struct SessionPoseOptions {
    std::string estimator = "smoother";
    RootMotion root = RootMotion::FixedHip;
    bool estimateMounting = true; ///< false: the thesis's nominal straps (BodyTrackerParams)
    std::map<int, MountingCorrection> corrections; ///< by node id
    SessionOrientation::Options orientation;       ///< threads, progress, cancel
};

/// The orientation and body steps for a synchronized session: every node through the chosen
/// estimator, the standing window (the still lead-in before the first node moves) for the
/// mounts, then BodyTracker.
struct SessionPose {
    PoseTrack pose;
    std::vector<int> nodeIds;                                  ///< in the session's order
    std::vector<std::vector<Eigen::Quaterniond>> orientations; ///< node to earth, per node
    std::vector<Eigen::Quaterniond> mounts;                    ///< node to segment, per node
    std::size_t standingSamples = 0;                           ///< the standing window is [0, this)

    /// Throws what SessionOrientation and BodyTracker throw.
    static SessionPose run(const SynchronizedSession& session, const SessionManifest& manifest,
                           const SessionPoseOptions& options);
};

} // namespace inertialab
