#include "core/analysis/PoseEvaluation.h"

#include "core/analysis/OrientationError.h"
#include "core/analysis/TruthAlignedSession.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

PoseScores PoseEvaluation::evaluate(const std::filesystem::path& sessionFolder,
                                    const SessionPoseOptions& options)
{
    const TruthAlignedSession a = TruthAlignedSession::open(sessionFolder);
    const SessionPose estimate = SessionPose::run(a.synced, a.manifest, options);
    const PoseTrack& track = estimate.pose;
    PoseScores out;
    out.frames = track.size();
    std::array<double, kSegmentCount> total{};
    std::array<double, kSegmentCount> inclination{};
    std::array<double, kJointAngleCount> joint{};
    for (std::size_t i = 0; i < track.size(); ++i) {
        BodyPose truth;
        const double t = a.timeOf(0, i); // every node's sample i was taken at the same time
        for (Segment s : kAllSegments) {
            truth[s] = a.truth.segmentAt(s, t);
            const OrientationError e = OrientationError::between(track.poses[i][s], truth[s]);
            total[index(s)] += e.totalDeg * e.totalDeg;
            inclination[index(s)] += e.inclinationDeg * e.inclinationDeg;
        }
        const JointAngles trueAngles = JointAngles::of(truth);
        for (std::size_t j = 0; j < kJointAngleCount; ++j) {
            const double d = track.angles[i].deg[j] - trueAngles.deg[j];
            joint[j] += d * d;
        }
    }
    const auto n = static_cast<double>(std::max<std::size_t>(1, track.size()));
    for (Segment s : kAllSegments) {
        out.segments.push_back({s, track.tracked(s), std::sqrt(total[index(s)] / n),
                                std::sqrt(inclination[index(s)] / n)});
    }
    std::stable_partition(out.segments.begin(), out.segments.end(),
                          [](const SegmentPoseScore& s) { return s.tracked; });
    double sum = 0.0;
    for (JointAngle j : kAllJointAngles) {
        const double rmse = std::sqrt(joint[static_cast<std::size_t>(j)] / n);
        out.joints.push_back({j, rmse});
        sum += rmse;
    }
    out.meanJointAngleRmseDeg = sum / static_cast<double>(kJointAngleCount);
    return out;
}

} // namespace inertialab
