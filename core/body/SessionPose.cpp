#include "core/body/SessionPose.h"

#include "core/body/NodePlacement.h"
#include "core/body/StandingWindowFinder.h"

#include <algorithm>

namespace inertialab {

SessionPose SessionPose::run(const SynchronizedSession& session, const SessionManifest& manifest,
                             const SessionPoseOptions& options)
{
    return compute(session, manifest, options, nullptr);
}

SessionPose SessionPose::retrack(const SessionPose& previous, const std::string& previousEstimator,
                                 const SynchronizedSession& session,
                                 const SessionManifest& manifest, const SessionPoseOptions& options)
{
    const bool reusable = options.estimateMounting && previousEstimator == options.estimator &&
                          previous.orientations.size() == session.nodes.size();
    return compute(session, manifest, options, reusable ? &previous.orientations : nullptr);
}

SessionPose SessionPose::compute(const SynchronizedSession& session,
                                 const SessionManifest& manifest, const SessionPoseOptions& options,
                                 const std::vector<std::vector<Eigen::Quaterniond>>* orientations)
{
    const BodyModel model(manifest.segmentLengths);
    const double rate = session.report.rateHz;
    SessionPose out;
    // The lead-in: every node still, before the first one moves. Whatever the posture, the
    // subject faces forward there (the earth frame's x), so the headings are aligned in it.
    std::size_t leadIn = session.nodes.empty() ? 0 : session.nodes.front().stream.size();
    for (const SynchronizedNode& n : session.nodes) {
        leadIn = std::min(leadIn, SessionOrientation::stillSamples(n.stream.gyr, rate));
    }
    // The calibration pose: the first time everyone stands still (the lead-in itself unless the
    // session starts lying or sitting).
    std::vector<StandingWindowFinder::Node> finderNodes;
    for (std::size_t k = 0; k < session.nodes.size(); ++k) {
        finderNodes.push_back({session.report.nodes[k].location, &session.nodes[k].stream.gyr,
                               &session.nodes[k].stream.acc});
    }
    const auto standing = StandingWindowFinder::find(finderNodes, model, rate);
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
            const auto c = options.corrections.find(n.id);
            const Eigen::Quaterniond correction = c != options.corrections.end()
                                                      ? c->second.rotation()
                                                      : Eigen::Quaterniond::Identity();
            orientation.initial.push_back(
                (correction * NodePlacement::nominalMount(location, model)).normalized());
        }
        BodyTrackerNode b;
        b.id = n.id;
        b.location = location;
        if (const auto& w = standing[k]) {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (std::size_t i = w->begin; i < w->end; ++i) {
                sum += n.stream.acc[i];
            }
            b.gravityAtStanding = sum;
            out.standing.emplace_back(std::make_pair(w->begin, w->end));
        } else {
            b.gravityAtStanding =
                NodePlacement::nominalMount(location, model).conjugate() * Eigen::Vector3d::UnitZ();
            out.standing.emplace_back();
            if (options.estimateMounting) {
                out.warnings.push_back("node " + std::to_string(n.id) + " (" + toLabel(location) +
                                       ") is never upright and still, so its mount could not be "
                                       "calibrated; the nominal strap is used.");
            }
        }
        if (const auto c = options.corrections.find(n.id); c != options.corrections.end()) {
            b.correction = c->second;
        }
        tracked.push_back(b);
        out.nodeIds.push_back(n.id);
    }
    out.orientations = orientations != nullptr
                           ? *orientations
                           : SessionOrientation::run(signals, options.estimator, rate, orientation);
    for (std::size_t k = 0; k < tracked.size(); ++k) {
        tracked[k].orientation = &out.orientations[k];
    }
    BodyTrackerParams params;
    params.root = options.root;
    params.estimateMounting = options.estimateMounting;
    params.hingeHeading = options.hingeHeading;
    params.headingSample = leadIn / 2;
    out.mounts = BodyTracker::mounts(model, tracked, params);
    out.pose = BodyTracker::track(model, tracked, rate, params);
    return out;
}

} // namespace inertialab
