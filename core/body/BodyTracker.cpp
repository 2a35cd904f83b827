#include "core/body/BodyTracker.h"

#include "core/Error.h"
#include "core/body/JointHeadingCorrection.h"
#include "core/body/MountingCalibration.h"
#include "core/body/NodePlacement.h"
#include "core/body/RootPlacement.h"

namespace inertialab {

std::vector<Eigen::Quaterniond> BodyTracker::mounts(const BodyModel& model,
                                                    const std::vector<BodyTrackerNode>& nodes,
                                                    const BodyTrackerParams& params)
{
    std::vector<Eigen::Quaterniond> out;
    for (const BodyTrackerNode& n : nodes) {
        const Eigen::Quaterniond base =
            params.estimateMounting
                ? MountingCalibration::fromStanding(n.location, n.gravityAtStanding, model)
                : NodePlacement::nominalMount(n.location, model);
        out.push_back((n.correction.rotation() * base).normalized());
    }
    return out;
}

PoseTrack BodyTracker::track(const BodyModel& model, const std::vector<BodyTrackerNode>& nodes,
                             double rateHz, const BodyTrackerParams& params)
{
    PoseTrack t;
    t.rateHz = rateHz;
    const std::size_t n = nodes.empty() || nodes.front().orientation == nullptr
                              ? 0
                              : nodes.front().orientation->size();
    for (const BodyTrackerNode& node : nodes) {
        if (node.orientation == nullptr || node.orientation->size() != n) {
            throw Error("node " + std::to_string(node.id) +
                        "'s orientation track is missing or of another length than the others'.");
        }
        const Segment s = NodePlacement::segmentOf(node.location);
        if (t.driver[index(s)]) {
            throw Error("nodes " + std::to_string(*t.driver[index(s)]) + " and " +
                        std::to_string(node.id) + " both drive the " + std::string(toKey(s)) +
                        "; each segment takes one node.");
        }
        t.driver[index(s)] = node.id;
    }
    const std::vector<Eigen::Quaterniond> mount = mounts(model, nodes, params);
    std::vector<Eigen::Quaterniond> inverseMount;
    std::vector<Eigen::Quaterniond> heading;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        inverseMount.push_back(mount[k].conjugate());
        const std::size_t at = std::min(params.headingSample, n == 0 ? 0 : n - 1);
        heading.push_back(
            params.estimateMounting && n > 0
                ? MountingCalibration::headingAlignment((*nodes[k].orientation)[at], mount[k])
                : Eigen::Quaterniond::Identity());
    }

    t.poses.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        BodyPose& pose = t.poses[i];
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const Segment s = NodePlacement::segmentOf(nodes[k].location);
            pose[s] = (heading[k] * (*nodes[k].orientation)[i] * inverseMount[k]).normalized();
        }
        // kAllSegments lists parents first: an untracked segment takes its parent's turn.
        for (Segment s : kAllSegments) {
            if (!t.driver[index(s)]) {
                const auto parent = model.parent(s);
                pose[s] = parent ? pose[*parent] : Eigen::Quaterniond::Identity();
            }
        }
    }
    if (params.hingeHeading) {
        std::array<bool, kSegmentCount> tracked{};
        for (Segment s : kAllSegments) {
            tracked[index(s)] = t.tracked(s);
        }
        JointHeadingCorrection::apply(t.poses, tracked, rateHz, params.headingSample);
        for (BodyPose& pose : t.poses) {
            for (Segment s : kAllSegments) {
                if (!t.driver[index(s)]) {
                    const auto parent = model.parent(s);
                    pose[s] = parent ? pose[*parent] : Eigen::Quaterniond::Identity();
                }
            }
        }
    }
    RootPlacement::apply(model, params.root, t.poses, rateHz);
    t.joints.resize(n);
    t.angles.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        t.joints[i] = model.jointPositions(t.poses[i]);
        t.angles[i] = JointAngles::of(t.poses[i]);
    }
    return t;
}

} // namespace inertialab
