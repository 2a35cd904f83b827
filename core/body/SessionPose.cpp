#include "core/body/SessionPose.h"

#include "core/body/NodePlacement.h"

#include <algorithm>

namespace inertialab {

SessionPose SessionPose::run(const SynchronizedSession& session, const SessionManifest& manifest,
                             const SessionPoseOptions& options)
{
    const BodyModel model(manifest.segmentLengths);
    const double rate = session.report.rateHz;
    SessionPose out;
    // The standing window: every node still, before the first one moves.
    out.standingSamples = session.nodes.empty() ? 0 : session.nodes.front().stream.size();
    for (const SynchronizedNode& n : session.nodes) {
        out.standingSamples =
            std::min(out.standingSamples, SessionOrientation::stillSamples(n.stream.gyr, rate));
    }
    std::vector<NodeSignals> signals;
    std::vector<BodyTrackerNode> tracked;
    SessionOrientation::Options orientation = options.orientation;
    orientation.initial.clear();
    for (std::size_t k = 0; k < session.nodes.size(); ++k) {
        const SynchronizedNode& n = session.nodes[k];
        const BodyLocation location = session.report.nodes[k].location;
        signals.push_back({n.id, &n.stream.gyr, &n.stream.acc});
        if (!options.estimateMounting) {
            // The thesis: the node is taken to sit exactly as strapped nominally on an upright
            // segment facing forward, so its track starts there.
            orientation.initial.push_back(NodePlacement::nominalMount(location, model));
        }
        BodyTrackerNode b;
        b.id = n.id;
        b.location = location;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < out.standingSamples; ++i) {
            sum += n.stream.acc[i];
        }
        b.gravityAtStanding = sum;
        if (const auto c = options.corrections.find(n.id); c != options.corrections.end()) {
            b.correction = c->second;
        }
        tracked.push_back(b);
        out.nodeIds.push_back(n.id);
    }
    out.orientations = SessionOrientation::run(signals, options.estimator, rate, orientation);
    for (std::size_t k = 0; k < tracked.size(); ++k) {
        tracked[k].orientation = &out.orientations[k];
    }
    BodyTrackerParams params;
    params.root = options.root;
    params.estimateMounting = options.estimateMounting;
    params.standingSample = out.standingSamples / 2;
    out.mounts = BodyTracker::mounts(model, tracked, params);
    out.pose = BodyTracker::track(model, tracked, rate, params);
    return out;
}

} // namespace inertialab
