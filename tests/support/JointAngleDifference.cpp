#include "tests/support/JointAngleDifference.h"

#include "core/pipeline/ProcessedSession.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace inertialab::test {
namespace {

constexpr double kNotComparable = 1e9;

/// The worst difference of `angles` over the frames, or kNotComparable when the tracks differ
/// in length.
double worstOf(const PoseTrack& pa, const PoseTrack& pb, const std::vector<JointAngle>& angles,
               const char* what)
{
    if (pa.size() != pb.size() || pa.size() < 1000) {
        std::fprintf(stderr, "frames: %zu and %zu\n", pa.size(), pb.size());
        return kNotComparable;
    }
    double worst = 0.0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        for (JointAngle j : angles) {
            worst = std::max(worst, std::abs(pa.angles[i][j] - pb.angles[i][j]));
        }
    }
    std::fprintf(stderr, "worst %s joint angle difference (%zu angles): %.4f deg over %zu frames\n",
                 what, angles.size(), worst, pa.size());
    return worst;
}

} // namespace

double worstLowerBodyAngleDifference(const std::filesystem::path& a, const std::filesystem::path& b)
{
    const ProcessedSession sa = ProcessedSession::open(a);
    const ProcessedSession sb = ProcessedSession::open(b);
    const PoseTrack& pa = sa.pose({})->pose;
    const PoseTrack& pb = sb.pose({})->pose;
    for (Segment s : {Segment::Pelvis, Segment::RightThigh, Segment::LeftThigh, Segment::RightCalf,
                      Segment::LeftCalf, Segment::RightFoot, Segment::LeftFoot}) {
        if (!pa.tracked(s) || !pb.tracked(s)) {
            std::fprintf(stderr, "%s is not tracked in both\n", std::string(toKey(s)).c_str());
            return kNotComparable;
        }
    }
    if (pb.tracked(Segment::Trunk)) {
        return kNotComparable;
    }
    return worstOf(pa, pb,
                   {JointAngle::RightHipFlexion, JointAngle::RightHipAbduction,
                    JointAngle::LeftHipFlexion, JointAngle::LeftHipAbduction,
                    JointAngle::RightKneeFlexion, JointAngle::LeftKneeFlexion},
                   "lower-body");
}

double worstTrackedAngleDifference(const std::filesystem::path& a, const std::filesystem::path& b)
{
    const ProcessedSession sa = ProcessedSession::open(a);
    const ProcessedSession sb = ProcessedSession::open(b);
    const PoseTrack& pa = sa.pose({})->pose;
    const PoseTrack& pb = sb.pose({})->pose;
    for (Segment s : kAllSegments) {
        if (pa.tracked(s) != pb.tracked(s)) {
            std::fprintf(stderr, "%s is tracked in one only\n", std::string(toKey(s)).c_str());
            return kNotComparable;
        }
    }
    std::vector<JointAngle> tracked;
    for (JointAngle j : kAllJointAngles) {
        const auto [proximal, distal] = segmentsOf(j);
        if (pa.tracked(proximal) && pa.tracked(distal)) {
            tracked.push_back(j);
        }
    }
    return worstOf(pa, pb, tracked, "tracked");
}

} // namespace inertialab::test
