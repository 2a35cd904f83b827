#pragma once

#include "core/body/BodyTracker.h"
#include "core/orientation/SessionOrientation.h"
#include "core/session/SessionManifest.h"
#include "core/sync/SessionSynchronizer.h"

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace inertialab {

struct SessionPoseOptions {
    std::string estimator = "smoother";
    RootMotion root = RootMotion::FixedHip;
    bool estimateMounting = true; ///< false: the thesis's nominal straps (BodyTrackerParams)
    bool hingeHeading = true;     ///< keep headings consistent across knees and elbows
    std::map<int, MountingCorrection> corrections; ///< by node id
    SessionOrientation::Options orientation;       ///< threads, progress, cancel
};

/// The orientation and body steps for a synchronized session: every node through the chosen
/// estimator, the mounts from the first time the subject stands still (StandingWindowFinder),
/// the headings aligned in the still lead-in, then BodyTracker.
struct SessionPose {
    PoseTrack pose;
    std::vector<int> nodeIds;                                  ///< in the session's order
    std::vector<std::vector<Eigen::Quaterniond>> orientations; ///< node to earth, per node
    std::vector<Eigen::Quaterniond> mounts;                    ///< node to segment, per node
    /// Per node, where its mount was calibrated ([begin, end) samples); empty when its segment
    /// was never upright and still (then its nominal strap is used).
    std::vector<std::optional<std::pair<std::size_t, std::size_t>>> standing;
    std::vector<std::string> warnings;

    /// Throws what SessionOrientation and BodyTracker throw.
    static SessionPose run(const SynchronizedSession& session, const SessionManifest& manifest,
                           const SessionPoseOptions& options);
    /// The body step again on `previous`'s node orientations, with other mounting corrections,
    /// root motion or heading options (what the mounting panel changes while dragging): the
    /// same as run() with `options` but without the orientation step, unless the nominal
    /// straps are used (the corrections then move where the tracks start) or the estimator
    /// differs, when it is run().
    static SessionPose retrack(const SessionPose& previous, const std::string& previousEstimator,
                               const SynchronizedSession& session, const SessionManifest& manifest,
                               const SessionPoseOptions& options);

    /// The body step on node orientations computed before for the same session and estimator
    /// (ResultCache): what run() gives, without the orientation step. Only for
    /// options.estimateMounting (otherwise the corrections move where the tracks start).
    static SessionPose fromOrientations(const SynchronizedSession& session,
                                        const SessionManifest& manifest,
                                        const SessionPoseOptions& options,
                                        const std::vector<std::vector<Eigen::Quaterniond>>& known)
    {
        return compute(session, manifest, options, &known);
    }

private:
    static SessionPose compute(const SynchronizedSession& session, const SessionManifest& manifest,
                               const SessionPoseOptions& options,
                               const std::vector<std::vector<Eigen::Quaterniond>>* orientations);
};

} // namespace inertialab
