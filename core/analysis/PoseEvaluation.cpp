#include "core/analysis/PoseEvaluation.h"

#include "core/Error.h"
#include "core/analysis/OrientationError.h"
#include "core/analysis/TruthAlignedSession.h"
#include "core/body/MountingCalibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertialab {

PoseScores PoseEvaluation::evaluate(const std::filesystem::path& sessionFolder,
                                    const SessionPoseOptions& options)
{
    const TruthAlignedSession a = TruthAlignedSession::open(sessionFolder);
    const SessionPose estimate = SessionPose::run(a.synced, a.manifest, options);
    const PoseTrack& track = estimate.pose;
    if (track.size() == 0) {
        throw Error("the session has no samples that every node covers, so there is no pose to "
                    "score.",
                    a.folder);
    }
    PoseScores out;
    out.frames = track.size();
    out.syncWarnings = a.synced.report.warningLines();
    std::array<double, kSegmentCount> total{};
    std::array<double, kSegmentCount> inclination{};
    std::array<double, kJointAngleCount> joint{};
    // Each segment's heading error (about earth z), per frame, for the relative scores.
    std::vector<std::array<double, kSegmentCount>> headingError(track.size());
    for (std::size_t i = 0; i < track.size(); ++i) {
        const BodyPose truth = a.truthPoseAt(i);
        for (Segment s : kAllSegments) {
            const OrientationError e = OrientationError::between(track.poses[i][s], truth[s]);
            total[index(s)] += e.totalDeg * e.totalDeg;
            inclination[index(s)] += e.inclinationDeg * e.inclinationDeg;
            const Eigen::Quaterniond h =
                MountingCalibration::headingOf(track.poses[i][s] * truth[s].conjugate());
            headingError[i][index(s)] = 2.0 * std::atan2(h.z(), h.w()) * 180.0 / std::numbers::pi;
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
    int tracked = 0;
    for (JointAngle j : kAllJointAngles) {
        const double rmse = std::sqrt(joint[static_cast<std::size_t>(j)] / n);
        const auto [proximal, distal] = segmentsOf(j);
        const bool both = track.tracked(proximal) && track.tracked(distal);
        out.joints.push_back({j, rmse, both});
        sum += both ? rmse : 0.0;
        tracked += both ? 1 : 0;
    }
    out.meanJointAngleRmseDeg = tracked > 0 ? sum / tracked : 0.0;
    const std::array<std::pair<Segment, Segment>, 9> pairs = {
        {{Segment::RightThigh, Segment::RightCalf},
         {Segment::LeftThigh, Segment::LeftCalf},
         {Segment::RightUpperArm, Segment::RightLowerArm},
         {Segment::LeftUpperArm, Segment::LeftLowerArm},
         {Segment::Pelvis, Segment::Trunk},
         {Segment::Pelvis, Segment::RightThigh},
         {Segment::Pelvis, Segment::LeftThigh},
         {Segment::RightLowerArm, Segment::RightHand},
         {Segment::LeftLowerArm, Segment::LeftHand}}};
    for (const auto& [a, b] : pairs) {
        if (!track.tracked(a) || !track.tracked(b) || track.size() < 2) {
            continue;
        }
        // Relative error, unwrapped; then its RMS and least-squares slope against time.
        double previous = 0.0;
        double offset = 0.0;
        double st = 0, se = 0, stt = 0, ste = 0, see = 0;
        for (std::size_t i = 0; i < track.size(); ++i) {
            double e = headingError[i][index(b)] - headingError[i][index(a)];
            e = std::remainder(e, 360.0);
            if (i > 0) {
                offset -= 360.0 * std::round((e + offset - previous) / 360.0);
            }
            e += offset;
            previous = e;
            const double t = static_cast<double>(i) / track.rateHz / 60.0; // min
            st += t;
            se += e;
            stt += t * t;
            ste += t * e;
            see += e * e;
        }
        const auto m = static_cast<double>(track.size());
        const double slope = (m * ste - st * se) / (m * stt - st * st);
        out.relativeHeading.push_back({a, b, std::sqrt(see / m), slope});
    }
    return out;
}

} // namespace inertialab
