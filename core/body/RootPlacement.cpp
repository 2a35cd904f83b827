#include "core/body/RootPlacement.h"

#include "core/body/FloorLevels.h"
#include "core/body/StanceSequence.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace inertialab {

namespace {

/// Share of a landing's height correction applied per frame at 50 Hz (about 0.1 s to settle),
/// so that the hip does not jump when a foot is put on the level it stands on.
constexpr double kSettlePerFrameAt50Hz = 0.2;

} // namespace

void RootPlacement::apply(const BodyModel& model, RootMotion motion, std::vector<BodyPose>& poses,
                          double rateHz)
{
    Eigen::Vector3d root(0.0, 0.0, model.standingHipHeight());
    if (motion == RootMotion::FixedHip) {
        for (BodyPose& p : poses) {
            p.root = root;
        }
        return;
    }
    if (poses.empty()) {
        return;
    }
    // Foot contact: the nodes do not see the feet (Table 5.2 has none), so each foot is taken
    // flat under its ankle. The ankles relative to the hip tell which foot is down
    // (StanceSequence); that one does not slide, so the hip moves by minus its step.
    std::vector<std::array<Eigen::Vector3d, 2>> ankles(poses.size());
    std::vector<Eigen::Vector3d> forward(poses.size());
    for (std::size_t t = 0; t < poses.size(); ++t) {
        BodyPose at = poses[t];
        at.root.setZero();
        const auto joints = model.jointPositions(at);
        ankles[t] = {joints[index(Segment::RightFoot)], joints[index(Segment::LeftFoot)]};
        Eigen::Vector3d ahead = at[Segment::Pelvis] * Eigen::Vector3d::UnitX();
        ahead.z() = 0.0;
        forward[t] = ahead.norm() > 1e-6 ? ahead.normalized() : Eigen::Vector3d::Zero();
    }
    const std::vector<std::uint8_t> stance = StanceSequence::of(ankles, forward, rateHz);
    // Start with the lower foot on the floor, whatever the first posture (lying, sitting), so
    // that the body stands on the floor once it stands up.
    root.z() = BodyModel::kAnkleHeight - std::min(ankles[0][0].z(), ankles[0][1].z());
    FloorLevels floor(BodyModel::kAnkleHeight);
    double settling = 0.0; // height correction still to apply, m
    const double settlePerFrame = 1.0 - std::pow(1.0 - kSettlePerFrameAt50Hz, 50.0 / rateHz);
    // Where each ankle last stood (earth frame), and on which level: how far a foot went, and
    // how far it rose, before it comes down.
    std::array<Eigen::Vector3d, 2> stood = {root + ankles[0][0], root + ankles[0][1]};
    // (A foot above the lower one at the start stands on a stair: a level of its own.)
    std::array<double, 2> level = {floor.landing(stood[0].z(), stood[0].z(), 0.0),
                                   floor.landing(stood[1].z(), stood[1].z(), 0.0)};
    poses[0].root = root;
    for (std::size_t t = 1; t < poses.size(); ++t) {
        const std::uint8_t f = stance[t];
        root += ankles[t - 1][f] - ankles[t][f];
        if (f != stance[t - 1]) {
            // A foot comes down: on the level it is nearest to, if it is near one or did not
            // come down as on a stair. Its height counts the correction still settling, which
            // the new level replaces.
            const Eigen::Vector3d at = root + ankles[t][f];
            const double travel = (at - stood[f]).head<2>().norm();
            const double height = at.z();
            level[f] = floor.landing(height + settling, level[f], travel);
            settling = level[f] - height;
        }
        stood[f] = root + ankles[t][f];
        const double now = settlePerFrame * settling;
        root.z() += now;
        settling -= now;
        poses[t].root = root;
    }
}

} // namespace inertialab
