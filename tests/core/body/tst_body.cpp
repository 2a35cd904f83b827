// The body step against known truth: placements, mounting from standing, joint angles and the
// tracker on constructed poses.
#include "core/Error.h"
#include "core/analysis/OrientationError.h"
#include "core/body/BodyTracker.h"
#include "core/body/JointAngles.h"
#include "core/body/JointHeadingCorrection.h"
#include "core/body/MountingCalibration.h"
#include "core/body/MountingSettings.h"
#include "core/body/NodePlacement.h"
#include "core/body/RootPlacement.h"
#include "core/body/SegmentAngles.h"
#include "core/simulate/NodeMount.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <numbers>
#include <random>

using namespace inertialab;

namespace {

constexpr double kRad = std::numbers::pi / 180.0;

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double deg)
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kRad, axis.normalized()));
}

/// A planted gait by inverse kinematics, in the sagittal plane: the hip moves forward at a
/// steady speed; each foot (ankle) stays where it was put and, in the middle 80 % of a step
/// (both feet are down in the rest), swings on an arc to its next place; thigh and calf angles
/// follow from the two-link leg. Each step one foot moves `stride` forward and two `rise` up
/// (it passes the other; a negative stride walks backwards, a negative rise down); equal legs
/// (the left calf as long as the right). Returns the poses and the true hip path.
struct PlantedGait {
    std::vector<BodyPose> poses;
    std::vector<Eigen::Vector3d> hip;
    bool reachable = true; ///< every ankle within its leg's length of the hip
};

PlantedGait plantedGait(const BodyModel& model, int steps, double stride, double rise)
{
    const double thigh = model.lengths().rightThigh;
    const double calf = model.lengths().rightCalf;
    const int perStep = 50;
    const double hipAboveFeet = 0.8 * (thigh + calf); // above the feet's mean height, m
    // Feet: the right starts a quarter stride behind the hip, the left a quarter ahead and
    // one rise up (on the first stair).
    Eigen::Vector2d right(-0.25 * stride, BodyModel::kAnkleHeight);
    Eigen::Vector2d left(0.25 * stride, BodyModel::kAnkleHeight + rise);
    PlantedGait g;
    for (int k = 0; k < steps; ++k) {
        const bool rightSwings = k % 2 == 0;
        const Eigen::Vector2d from = rightSwings ? right : left;
        const Eigen::Vector2d to = from + Eigen::Vector2d(stride, 2 * rise);
        for (int i = 0; i < perStep; ++i) {
            const double f = static_cast<double>(i) / perStep;
            const double swing = std::clamp((f - 0.1) / 0.8, 0.0, 1.0);
            const double s = 0.5 - 0.5 * std::cos(std::numbers::pi * swing); // smooth 0..1
            Eigen::Vector2d foot = from + s * (to - from);
            foot.y() += (0.08 + 0.5 * std::max(0.0, to.y() - from.y())) *
                        std::sin(std::numbers::pi * swing);
            if (rightSwings) {
                right = foot;
            } else {
                left = foot;
            }
            const Eigen::Vector2d hipXz(0.5 * stride * (k + f), BodyModel::kAnkleHeight +
                                                                    rise * (k + f + 0.5) +
                                                                    hipAboveFeet);
            BodyPose p;
            for (const bool isRight : {true, false}) {
                const Eigen::Vector2d d = (isRight ? right : left) - hipXz; // hip to ankle
                const double reach = d.norm();
                g.reachable = g.reachable && reach < thigh + calf;
                // Knee angle from the law of cosines; the thigh's angle from the vertical.
                const double knee =
                    std::numbers::pi -
                    std::acos((thigh * thigh + calf * calf - reach * reach) / (2 * thigh * calf));
                const double toFoot = std::atan2(d.x(), -d.y());
                const double thighAngle =
                    toFoot + std::asin(calf * std::sin(knee) / reach); // knee forward
                const Eigen::Quaterniond q =
                    Eigen::Quaterniond(Eigen::AngleAxisd(thighAngle, -Eigen::Vector3d::UnitY()));
                const Eigen::Quaterniond c =
                    q * Eigen::Quaterniond(Eigen::AngleAxisd(knee, Eigen::Vector3d::UnitY()));
                p[isRight ? Segment::RightThigh : Segment::LeftThigh] = q;
                p[isRight ? Segment::RightCalf : Segment::LeftCalf] = c;
                p[isRight ? Segment::RightFoot : Segment::LeftFoot] = c;
            }
            g.poses.push_back(p);
            g.hip.emplace_back(hipXz.x(), 0.0, hipXz.y());
        }
    }
    return g;
}

/// Leg errors like the estimators': each thigh and calf turned by up to `deg` about every
/// axis, steadily and varying over 5-20 s (frames at 50 Hz), plus `whiteDeg` of white noise.
/// The feet follow their calves.
void addLegErrors(std::vector<BodyPose>& poses, double deg, double whiteDeg)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> white(0.0, whiteDeg * kRad);
    for (const Segment s :
         {Segment::RightThigh, Segment::RightCalf, Segment::LeftThigh, Segment::LeftCalf}) {
        std::array<double, 3> offset{}, amplitude{}, period{}, phase{};
        for (int k = 0; k < 3; ++k) {
            offset[k] = deg * kRad * (2 * unit(rng) - 1);
            amplitude[k] = deg * kRad * unit(rng);
            period[k] = 5.0 + 15.0 * unit(rng);
            phase[k] = 2 * std::numbers::pi * unit(rng);
        }
        for (std::size_t t = 0; t < poses.size(); ++t) {
            Eigen::Vector3d e;
            for (int k = 0; k < 3; ++k) {
                e[k] = offset[k] +
                       amplitude[k] *
                           std::sin(2 * std::numbers::pi * t / (50.0 * period[k]) + phase[k]) +
                       white(rng);
            }
            poses[t][s] =
                poses[t][s] * Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.normalized()));
        }
    }
    for (BodyPose& p : poses) {
        p[Segment::RightFoot] = p[Segment::RightCalf];
        p[Segment::LeftFoot] = p[Segment::LeftCalf];
    }
}

constexpr double kDriftRateHz = 50.0;
constexpr std::size_t kFiveMinutes = 15000; ///< frames at kDriftRateHz

/// Five minutes of a motion (`motion(t)`, t in s) as the truth, and as a tracker would see it
/// with heading drift (`drift(t, pose)` turns the pose's segments away).
template <typename Motion, typename Drift>
std::pair<std::vector<BodyPose>, std::vector<BodyPose>> fiveMinutesOf(Motion motion, Drift drift)
{
    std::vector<BodyPose> truth(kFiveMinutes);
    std::vector<BodyPose> drifted(kFiveMinutes);
    for (std::size_t i = 0; i < kFiveMinutes; ++i) {
        const double t = static_cast<double>(i) / kDriftRateHz;
        truth[i] = motion(t);
        drifted[i] = truth[i];
        drift(t, drifted[i]);
    }
    return {truth, drifted};
}

/// How far a segment's heading is from the truth's, deg.
double headingErrorDeg(const BodyPose& pose, const BodyPose& truth, Segment s)
{
    const Eigen::Quaterniond h = MountingCalibration::headingOf(pose[s] * truth[s].conjugate());
    return std::abs(2 * std::atan2(h.z(), h.w())) / kRad;
}

} // namespace

class TstBody : public QObject {
    Q_OBJECT
private slots:
    void segmentInclinationAndDifference()
    {
        // Upright, the trunk tipped 30 deg forward, a thigh swung 20 deg (its axis hangs, so
        // it is measured from straight down), and a forearm turned 40 deg about its own axis,
        // which does not incline it but is 40 deg away from the upright frame.
        const BodyModel model;
        std::vector<BodyPose> poses(2);
        const auto deg = [](double d) { return d * std::numbers::pi / 180.0; };
        poses[1][Segment::Trunk] =
            Eigen::Quaterniond(Eigen::AngleAxisd(deg(30.0), Eigen::Vector3d::UnitY()));
        poses[1][Segment::RightThigh] =
            Eigen::Quaterniond(Eigen::AngleAxisd(deg(-20.0), Eigen::Vector3d::UnitY()));
        poses[1][Segment::RightLowerArm] = Eigen::Quaterniond(
            Eigen::AngleAxisd(deg(40.0), model.axis(Segment::RightLowerArm).normalized()));
        for (const auto& [s, expected] :
             std::vector<std::pair<Segment, double>>{{Segment::Trunk, 30.0},
                                                     {Segment::RightThigh, 20.0},
                                                     {Segment::RightLowerArm, 0.0}}) {
            const std::vector<double> inc = SegmentAngles::inclinationDeg(poses, model, s);
            QCOMPARE(inc.size(), std::size_t{2});
            QVERIFY(std::abs(inc[0]) < 1e-6);
            QVERIFY2(std::abs(inc[1] - expected) < 1e-6, qPrintable(QString::number(inc[1])));
        }
        const std::vector<BodyPose> upright(3);
        const std::vector<double> d =
            SegmentAngles::differenceDeg(poses, upright, Segment::RightLowerArm);
        QCOMPARE(d.size(), std::size_t{2}); // the frames both have
        QVERIFY(std::abs(d[0]) < 1e-6);
        QVERIFY(std::abs(d[1] - 40.0) < 1e-6);
    }

    void nominalMountFollowsTable52()
    {
        // x along the segment towards the proximal joint, z out of the skin.
        const BodyModel model;
        const Eigen::Quaterniond thigh =
            NodePlacement::nominalMount(BodyLocation::RightThigh, model);
        QVERIFY((thigh * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
        QVERIFY((thigh * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm() < 1e-12);
        const Eigen::Quaterniond back = NodePlacement::nominalMount(BodyLocation::Back, model);
        QVERIFY((back * Eigen::Vector3d::UnitX() + model.axis(Segment::Trunk).normalized()).norm() <
                1e-12);
        QVERIFY((back * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitX()).norm() < 1e-12);
        QVERIFY(NodePlacement::segmentOf(BodyLocation::Waist) == Segment::Pelvis);
        QVERIFY(NodePlacement::segmentOf(BodyLocation::LeftCalf) == Segment::LeftCalf);
    }

    void standingRecoversTheTiltOfEveryStrap()
    {
        // 200 random straps at all 19 locations (the simulator's: +-12 deg about the skin
        // normal, +-5 deg tilts, the back node pitched 15 deg more): gravity fixes all but the
        // turn about the vertical, the one thing standing cannot show. What is left is that
        // turn, within the strap's +-5 deg roll about the segment axis (feet: below).
        const BodyModel model;
        std::mt19937_64 rng(3);
        double worstTilt = 0;
        double worstTurn = 0;
        double worstFootTurn = 0;
        for (int k = 0; k < 200; ++k) {
            const BodyLocation location =
                kAllBodyLocations[static_cast<std::size_t>(k) % kAllBodyLocations.size()];
            const NodeMount truth = NodeMount::strap(location, model, rng);
            const Eigen::Vector3d gravity =
                truth.rotation.conjugate() * Eigen::Vector3d(0, 0, 9.81);
            const Eigen::Quaterniond estimate =
                MountingCalibration::fromStanding(location, gravity, model);
            // Both put the segment's z where the node saw gravity ...
            worstTilt = std::max(
                worstTilt,
                ((estimate.conjugate() * Eigen::Vector3d::UnitZ()) - gravity.normalized()).norm());
            // ... and differ by a turn about the segment's vertical only.
            const Eigen::Quaterniond diff = estimate * truth.rotation.conjugate();
            QVERIFY((diff * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm() < 1e-9);
            const double turn = 2 * std::acos(std::min(1.0, std::abs(diff.w()))) / kRad;
            // A foot's segment axis runs forward, so its strap's +-12 deg yaw about the skin
            // normal (the instep, 22 deg from vertical) is a turn about the vertical itself.
            const bool foot = NodePlacement::segmentOf(location) == Segment::RightFoot ||
                              NodePlacement::segmentOf(location) == Segment::LeftFoot;
            (foot ? worstFootTurn : worstTurn) = std::max(foot ? worstFootTurn : worstTurn, turn);
        }
        qInfo("standing: worst tilt residual %.2e, worst turn about the vertical %.2f deg "
              "(feet %.2f deg)",
              worstTilt, worstTurn, worstFootTurn);
        QVERIFY(worstTilt < 1e-9);
        QVERIFY(worstTurn < 5.5);
        QVERIFY(worstFootTurn > 5.5 && worstFootTurn < 12.5);
    }

    void headingAlignmentFacesForward()
    {
        const Eigen::Quaterniond mount = about({0.3, 1, 0.2}, 40);
        const Eigen::Quaterniond segment = about({0, 0, 1}, 70); // faces 70 deg to the left
        const Eigen::Quaterniond node = segment * mount;
        const Eigen::Quaterniond a = MountingCalibration::headingAlignment(node, mount);
        QVERIFY(
            (a * node * mount.conjugate()).isApprox(Eigen::Quaterniond::Identity(), 1e-12) ||
            (a * node * mount.conjugate()).coeffs().isApprox(-Eigen::Vector4d(0, 0, 0, 1), 1e-12));
    }

    void jointAnglesFollowTheirConventions()
    {
        BodyPose p;
        auto angle = [&](JointAngle j) { return JointAngles::of(p)[j]; };
        for (JointAngle j : kAllJointAngles) {
            QVERIFY2(std::abs(angle(j)) < 1e-9, toKey(j).data()); // standing: all zero
        }
        // Sitting: thighs forward 90 deg (a turn about -y lifts -z to +x), calves down again.
        p[Segment::RightThigh] = about({0, -1, 0}, 90);
        p[Segment::RightCalf] = Eigen::Quaterniond::Identity();
        QVERIFY(std::abs(angle(JointAngle::RightHipFlexion) - 90) < 1e-9);
        QVERIFY(std::abs(angle(JointAngle::RightKneeFlexion) - 90) < 1e-9);
        QVERIFY(std::abs(angle(JointAngle::RightHipAbduction)) < 1e-9);
        // Left leg out to the side by 20 deg (about +x moves -z towards +y): abduction +20.
        p[Segment::LeftThigh] = about({1, 0, 0}, 20);
        p[Segment::LeftCalf] = about({1, 0, 0}, 20);
        QVERIFY(std::abs(angle(JointAngle::LeftHipAbduction) - 20) < 1e-9);
        QVERIFY(std::abs(angle(JointAngle::LeftKneeFlexion)) < 1e-9);
        // The right leg out to its side (-y): also positive.
        p[Segment::RightThigh] = about({1, 0, 0}, -15);
        QVERIFY(std::abs(angle(JointAngle::RightHipAbduction) - 15) < 1e-9);
        // Right arm raised sideways to horizontal, forearm bent 60 deg.
        p[Segment::RightUpperArm] = about({1, 0, 0}, -90);
        p[Segment::RightLowerArm] = about({1, 0, 0}, -90) * about({0, -1, 0}, 60);
        QVERIFY(std::abs(angle(JointAngle::RightShoulderElevation) - 90) < 1e-9);
        QVERIFY(std::abs(angle(JointAngle::RightElbowFlexion) - 60) < 1e-9);
        // Trunk forward 30 deg and 10 deg to the right, with the pelvis turned 90 deg: the
        // angles are the trunk's own, in the pelvis's heading.
        const Eigen::Quaterniond turn = about({0, 0, 1}, 90);
        p[Segment::Pelvis] = turn;
        p[Segment::Trunk] = turn * about({0, 1, 0}, 30) * about({1, 0, 0}, 10);
        QVERIFY(std::abs(angle(JointAngle::TrunkInclination) - 30) < 1e-9);
        QVERIFY(std::abs(angle(JointAngle::TrunkLateralBend) - 10) < 1e-9);
        // Right foot: toes lifted 15 deg towards the shin (a turn about -y lifts +x up); left
        // shank leaning 10 deg forward over a flat foot is 10 deg of dorsiflexion too, and
        // pointing the left toes 30 deg is -30 + 10.
        p[Segment::RightFoot] = about({0, -1, 0}, 15);
        QVERIFY(std::abs(angle(JointAngle::RightAnkleDorsiflexion) - 15) < 1e-9);
        p[Segment::LeftCalf] = about({0, 1, 0}, 10);
        p[Segment::LeftFoot] = Eigen::Quaterniond::Identity();
        QVERIFY(std::abs(angle(JointAngle::LeftAnkleDorsiflexion) - 10) < 1e-9);
        p[Segment::LeftFoot] = about({0, 1, 0}, 30);
        QVERIFY(std::abs(angle(JointAngle::LeftAnkleDorsiflexion) + 20) < 1e-9);
        // The palms face the thighs: the right hand flexed 30 deg (about +x turns -z towards
        // +y, its palm's side) on the bent forearm; the left extended 20 deg (towards +y, the
        // back of the left hand).
        p[Segment::RightHand] = p[Segment::RightLowerArm] * about({1, 0, 0}, 30);
        QVERIFY(std::abs(angle(JointAngle::RightWristFlexion) - 30) < 1e-9);
        p[Segment::LeftHand] = about({1, 0, 0}, 20);
        QVERIFY(std::abs(angle(JointAngle::LeftWristFlexion) + 20) < 1e-9);
        // Every angle is relative to the body: turning the whole body changes none.
        BodyPose turned;
        for (Segment s : kAllSegments) {
            turned[s] = turn * p[s];
        }
        for (JointAngle j : kAllJointAngles) {
            QVERIFY2(std::abs(JointAngles::of(turned)[j] - angle(j)) < 1e-9, toKey(j).data());
        }
    }

    void trackerRebuildsTheBodyFromItsNodes()
    {
        // Node tracks made from a known motion and known straps, each in its own earth frame
        // (a random heading, as an estimator starting at heading 0 would have): the tracker
        // recovers every segment, and a missing node's segment follows its parent.
        const BodyModel model;
        std::mt19937_64 rng(8);
        std::uniform_real_distribution<double> headingDeg(-180, 180);
        std::vector<NodeMount> straps;
        std::vector<Eigen::Quaterniond> headings;
        for (BodyLocation l : kThesisBodyLocations) {
            NodeMount m = NodeMount::strap(l, model, rng);
            // Standing cannot see a turn about the segment's long axis; keep the strap free of
            // one here so that the comparison is exact.
            m.rotation = MountingCalibration::fromStanding(
                l, m.rotation.conjugate() * Eigen::Vector3d::UnitZ(), model);
            straps.push_back(m);
            headings.push_back(about({0, 0, 1}, headingDeg(rng)));
        }
        auto poseAt = [](std::size_t i) {
            BodyPose p;
            const double t = static_cast<double>(i) * 0.02;
            p[Segment::RightThigh] = about({0, -1, 0}, 60 * std::sin(t));
            p[Segment::RightCalf] = p[Segment::RightThigh] * about({0, 1, 0}, 40 * std::sin(t));
            p[Segment::Trunk] = about({0, 1, 0}, 20 * std::sin(0.5 * t));
            p[Segment::LeftUpperArm] = about({1, 0, 0}, 50 * std::sin(t));
            return p;
        };
        const std::size_t n = 500;
        std::vector<std::vector<Eigen::Quaterniond>> tracks(10);
        std::vector<BodyTrackerNode> nodes;
        for (std::size_t k = 0; k < 10; ++k) {
            for (std::size_t i = 0; i < n; ++i) {
                tracks[k].push_back(headings[k] * poseAt(i)[straps[k].segment] *
                                    straps[k].rotation);
            }
        }
        for (std::size_t k = 0; k < 10; ++k) {
            if (straps[k].location == BodyLocation::LeftUpperArm) {
                continue; // the session lacks it
            }
            BodyTrackerNode b;
            b.id = static_cast<int>(k) + 1;
            b.location = straps[k].location;
            b.orientation = &tracks[k];
            b.gravityAtStanding = straps[k].rotation.conjugate() * Eigen::Vector3d(0, 0, 9.81);
            nodes.push_back(b);
        }
        const PoseTrack t = BodyTracker::track(model, nodes, 50.0);
        QCOMPARE(t.size(), n);
        QVERIFY(!t.tracked(Segment::LeftUpperArm));
        QVERIFY(!t.tracked(Segment::Head));
        QVERIFY(t.tracked(Segment::RightCalf));
        double worst = 0;
        for (std::size_t i = 0; i < n; i += 7) {
            const BodyPose truth = poseAt(i);
            for (Segment s :
                 {Segment::RightThigh, Segment::RightCalf, Segment::Trunk, Segment::Pelvis}) {
                worst =
                    std::max(worst, OrientationError::between(t.poses[i][s], truth[s]).totalDeg);
            }
            // Untracked: the left upper arm follows the trunk.
            QVERIFY(t.poses[i][Segment::LeftUpperArm].isApprox(t.poses[i][Segment::Trunk], 1e-12));
            QVERIFY(std::abs(t.angles[i][JointAngle::RightKneeFlexion] -
                             JointAngles::of(truth)[JointAngle::RightKneeFlexion]) < 1e-6);
        }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
        // Fixed hip: the hip centre stays where it stood.
        QVERIFY((t.poses.back().root - t.poses.front().root).norm() < 1e-12);
    }

    void footContactWalksAsFarAsTheSteps()
    {
        // A planted gait built by hand: the stance leg (straight) swings over its foot from
        // +20 to -20 deg while the swing leg, knee bent, passes it; then the legs swap. Each
        // step carries the hip 2 L sin 20 deg forward, about 0.55 m for these legs (each foot
        // flat under its ankle). Ten steps: foot contact walks about 5.5 m, the fixed hip
        // none. (Legs of equal length here: Table 5.3's calves differ by 5 mm, and this gait
        // puts both feet down at once only for legs of one length.)
        SegmentLengths lengths;
        lengths.leftCalf = lengths.rightCalf;
        const BodyModel model(lengths);
        const double legDeg = 20.0;
        std::vector<BodyPose> poses;
        const int steps = 10;
        const int perStep = 50;
        for (int k = 0; k < steps; ++k) {
            const bool rightStance = k % 2 == 0;
            for (int i = 0; i < perStep; ++i) {
                const double f = static_cast<double>(i) / perStep;
                const double stance = legDeg * (1 - 2 * f); // +20 (ahead) to -20 (behind)
                const double knee = 40.0 * std::sin(std::numbers::pi * f);
                BodyPose p;
                // Forward swing is a turn about -y (it lifts -z towards +x).
                const Eigen::Quaterniond stanceLeg = about({0, -1, 0}, stance);
                const Eigen::Quaterniond swingThigh = about({0, -1, 0}, -stance + 0.5 * knee);
                const Eigen::Quaterniond swingCalf = swingThigh * about({0, 1, 0}, knee);
                const Segment st = rightStance ? Segment::RightThigh : Segment::LeftThigh;
                const Segment sc = rightStance ? Segment::RightCalf : Segment::LeftCalf;
                const Segment wt = rightStance ? Segment::LeftThigh : Segment::RightThigh;
                const Segment wc = rightStance ? Segment::LeftCalf : Segment::RightCalf;
                p[st] = stanceLeg;
                p[sc] = stanceLeg;
                p[wt] = swingThigh;
                p[wc] = swingCalf;
                p[Segment::RightFoot] = p[Segment::RightCalf];
                p[Segment::LeftFoot] = p[Segment::LeftCalf];
                poses.push_back(p);
            }
        }
        std::vector<BodyPose> fixed = poses;
        RootPlacement::apply(model, RootMotion::FootContact, poses);
        RootPlacement::apply(model, RootMotion::FixedHip, fixed);
        const double travelled = poses.back().root.x() - poses.front().root.x();
        const double expected = steps * 2 *
                                (model.lengths().rightThigh + model.lengths().rightCalf) *
                                std::sin(legDeg * kRad);
        qInfo("planted gait, 10 steps: the hip travels %.2f m (legs alone: %.2f m)", travelled,
              expected);
        // 5.50 measured (5.19 with the earlier lower-ankle rule, which kept the trailing foot
        // planted for a frame or two after each touch-down).
        QVERIFY(travelled > 0.98 * expected && travelled < 1.02 * expected);
        QVERIFY(std::abs(poses.back().root.y()) < 0.05);
        QVERIFY(std::abs(poses.back().root.z() - poses.front().root.z()) < 0.05);
        QVERIFY((fixed.back().root - fixed.front().root).norm() < 1e-12);
    }

    void mountingSettingsRoundTripAndRefuseBadFiles()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = MountingSettings::pathIn(dir.path().toStdString());
        QVERIFY(MountingSettings::load(file).corrections.empty()); // no file: none
        MountingSettings s;
        s.corrections[9] = {1.5, -12.25, 3.0};
        s.corrections[3] = {}; // zero: not written
        s.save(file);
        const MountingSettings back = MountingSettings::load(file);
        QCOMPARE(back.corrections.size(), std::size_t(1));
        QCOMPARE(back.corrections.at(9).pitchDeg, -12.25);
        QCOMPARE(back.corrections.at(9).rollDeg, 1.5);
        const auto expectError = [&](const std::string& text, const std::string& words) {
            std::ofstream(file) << text;
            try {
                MountingSettings::load(file);
                QFAIL(text.c_str());
            } catch (const FormatError& e) {
                QCOMPARE(e.file(), file);
                QVERIFY2(std::string(e.what()).find(words) != std::string::npos, e.what());
            }
        };
        expectError("{\"schema_version\": 1, \"nodes\": [", "line");
        expectError("{\"schema_version\": 2, \"nodes\": []}", "schema_version 2");
        expectError("{\"schema_version\": 1, \"nodes\": [{\"id\": 4, \"yaw_deg\": 400}]}",
                    "within +-180");
        expectError("{\"schema_version\": 1, \"nodes\": [{\"id\": 4}, {\"id\": 4}]}",
                    "listed twice");
    }

    void jointHeadingCorrectionTakesOutDrift()
    {
        // Knees bending and the hip swinging for 5 minutes; the calf's heading drifts away at
        // 6 deg/min and the thigh's at 10 deg/min against the pelvis (what gyro scale errors
        // do in turns). The correction takes out all but a few degrees: what is left is the
        // hip's flexion and abduction together, which tilt the thigh's lateral axis as a turn
        // about it would, and the start, where the low-passed offset that is the reference
        // already carries some later drift (measured: 4.6 deg thigh, 5.0 deg calf).
        auto [truth, drifted] = fiveMinutesOf(
            [](double t) {
                BodyPose p;
                p[Segment::Pelvis] = about({0, 0, 1}, 30 * std::sin(0.05 * t));
                p[Segment::RightThigh] = p[Segment::Pelvis] * about({0, -1, 0}, 40 * std::sin(t)) *
                                         about({1, 0, 0}, -5 * std::sin(0.7 * t));
                p[Segment::RightCalf] =
                    p[Segment::RightThigh] * about({0, 1, 0}, 30 + 30 * std::sin(1.3 * t));
                return p;
            },
            [](double t, BodyPose& p) {
                const Eigen::Quaterniond thighDrift = about({0, 0, 1}, 10 * t / 60.0);
                p[Segment::RightThigh] = thighDrift * p[Segment::RightThigh];
                p[Segment::RightCalf] =
                    about({0, 0, 1}, 6 * t / 60.0) * thighDrift * p[Segment::RightCalf];
            });
        const std::size_t n = truth.size();
        std::array<bool, kSegmentCount> tracked{};
        for (Segment s : {Segment::Pelvis, Segment::RightThigh, Segment::RightCalf}) {
            tracked[index(s)] = true;
        }
        JointHeadingCorrection::apply(drifted, tracked, kDriftRateHz, 0);
        // Away from the ends (the zero-phase low-pass has no past at the start and no future
        // at the end of a recording: a minute there sees half its window).
        double worstThigh = 0;
        double worstCalf = 0;
        double worstEnds = 0;
        for (std::size_t i = 0; i < n; i += 10) {
            const bool inside = i > 3000 && i < n - 3000;
            const double thigh = headingErrorDeg(drifted[i], truth[i], Segment::RightThigh);
            const double calf = headingErrorDeg(drifted[i], truth[i], Segment::RightCalf);
            if (inside) {
                worstThigh = std::max(worstThigh, thigh);
                worstCalf = std::max(worstCalf, calf);
            } else {
                worstEnds = std::max({worstEnds, thigh, calf});
            }
        }
        qInfo("5 min of drift (50 deg thigh, 80 deg calf): worst heading error left %.2f deg "
              "(thigh), %.2f deg (calf); %.2f deg in the first and last minute",
              worstThigh, worstCalf, worstEnds);
        QVERIFY(worstThigh < 5.5);
        QVERIFY(worstCalf < 6.0);
        QVERIFY(worstEnds < 16.0); // 14.0 measured, against 50 and 80 deg of drift
    }

    void jointHeadingCorrectionHoldsTheHandsToTheForearms()
    {
        // An arm swinging for 5 minutes with the wrist flexing and deviating a little; the
        // hand's heading drifts away from the forearm's at 10 deg/min. The wrist's flexion axis
        // (x: the palms face the thighs) is seen from both segments, as at a hinge.
        auto [truth, drifted] = fiveMinutesOf(
            [](double t) {
                BodyPose p;
                p[Segment::RightLowerArm] = about({0, -1, 0}, 30 + 30 * std::sin(t));
                p[Segment::RightHand] = p[Segment::RightLowerArm] *
                                        about({1, 0, 0}, 20 * std::sin(1.7 * t)) *
                                        about({0, 1, 0}, 5 * std::sin(0.9 * t));
                return p;
            },
            [](double t, BodyPose& p) {
                p[Segment::RightHand] = about({0, 0, 1}, 10 * t / 60.0) * p[Segment::RightHand];
            });
        std::array<bool, kSegmentCount> tracked{};
        tracked[index(Segment::RightLowerArm)] = true;
        tracked[index(Segment::RightHand)] = true;
        JointHeadingCorrection::apply(drifted, tracked, kDriftRateHz, 0);
        double worst = 0;
        for (std::size_t i = 3000; i < truth.size() - 3000; i += 10) {
            worst = std::max(worst, headingErrorDeg(drifted[i], truth[i], Segment::RightHand));
        }
        qInfo("5 min of 10 deg/min hand drift: worst heading error left %.2f deg", worst);
        QVERIFY(worst < 2.0);
    }

    void footContactFollowsAPlantedGaitAndClimbs_data()
    {
        QTest::addColumn<int>("steps");
        QTest::addColumn<double>("stride");
        QTest::addColumn<double>("rise");
        QTest::addColumn<double>("noiseDeg");
        QTest::newRow("level") << 10 << 0.6 << 0.0 << 0.0;
        // Stairs as building codes have them: 17 cm risers over 30 cm treads, step over step
        // (each foot goes two treads, 0.6 m, and two risers).
        QTest::newRow("up stairs") << 10 << 0.6 << 0.17 << 0.0;
        QTest::newRow("down stairs") << 10 << 0.6 << -0.17 << 0.0;
        // Steep ones (a ladder-like stair, 17 cm over 15 cm) and shallow ones (12 cm over 35 cm).
        QTest::newRow("steep stairs") << 10 << 0.3 << 0.17 << 0.0;
        QTest::newRow("shallow stairs") << 10 << 0.7 << 0.12 << 0.0;
        QTest::newRow("backwards") << 6 << -0.6 << 0.0 << 0.0;
        QTest::newRow("level, leg errors") << 60 << 0.6 << 0.0 << 1.0;
        QTest::newRow("short steps, leg errors") << 60 << 0.3 << 0.0 << 1.0;
        QTest::newRow("up stairs, leg errors") << 10 << 0.6 << 0.17 << 1.0;
        QTest::newRow("down stairs, leg errors") << 10 << 0.6 << -0.17 << 1.0;
    }
    void footContactFollowsAPlantedGaitAndClimbs()
    {
        // Gaits built by inverse kinematics with the feet planted and the hip at a steady pace
        // (docs/body.md, "Root motion"): foot contact recovers the hip's path from the leg
        // angles alone, on the level, up and down stairs (17 cm risers, 30 cm treads; steep and
        // shallow ones too) and backwards. With leg
        // errors like the estimators' (each thigh and calf off by up to `noiseDeg` about every
        // axis, steadily and varying over seconds, plus 0.1 deg of white noise) the floor
        // stays level over 60 steps and the stairs still go up.
        QFETCH(int, steps);
        QFETCH(double, stride);
        QFETCH(double, rise);
        QFETCH(double, noiseDeg);
        SegmentLengths lengths;
        lengths.leftCalf = lengths.rightCalf;
        lengths.leftThigh = lengths.rightThigh;
        const BodyModel model(lengths);
        PlantedGait g = plantedGait(model, steps, stride, rise);
        QVERIFY(g.reachable);
        if (noiseDeg > 0.0) {
            addLegErrors(g.poses, noiseDeg, 0.1);
        }
        RootPlacement::apply(model, RootMotion::FootContact, g.poses);
        double worst = 0;
        for (std::size_t t = 0; t < g.poses.size(); ++t) {
            worst = std::max(
                worst,
                ((g.poses[t].root - g.poses.front().root) - (g.hip[t] - g.hip.front())).norm());
        }
        const Eigen::Vector3d travelled = g.poses.back().root - g.poses.front().root;
        const Eigen::Vector3d truth = g.hip.back() - g.hip.front();
        qInfo("planted gait, %d steps of %.2f m, rise %.2f m, leg errors %.1f deg: hip moved "
              "(%.2f, %.2f) m, truly (%.2f, %.2f); worst %.3f m off",
              steps, stride, rise, noiseDeg, travelled.x(), travelled.z(), truth.x(), truth.z(),
              worst);
        // Without errors the hip is only ever off by the steps' discreteness; with them by a
        // few percent of the way (leg lengths projected through 1-degree tilts).
        const double allowed = noiseDeg > 0.0 ? 0.05 + 0.03 * truth.norm() : 0.01;
        QVERIFY2(worst < allowed, qPrintable(QString::number(worst)));
        // The floor does not climb or sink: each foot comes down on the level it stood on
        // (0.11 m up over the 60 steps with leg errors if it is not held; FloorLevels).
        QVERIFY(std::abs(travelled.z() - truth.z()) < 0.05);
    }

    void footContactStandingStaysPut()
    {
        // Ten minutes of standing on both feet with leg errors (1 deg, and 0.05 deg of white
        // noise: the estimators integrate the gyroscope and correct it over seconds, so their
        // errors change slowly). The stance may change feet, each change moving the hip by the
        // change of the estimated ankle-to-ankle vector since the last; the price of a change
        // keeps that from adding up (0.02 m measured; 0.22 m with 0.3 deg of white noise).
        const BodyModel model;
        std::vector<BodyPose> poses(30000);
        addLegErrors(poses, 1.0, 0.05);
        RootPlacement::apply(model, RootMotion::FootContact, poses);
        double farthest = 0;
        for (const BodyPose& p : poses) {
            farthest = std::max(farthest, (p.root - poses.front().root).norm());
        }
        qInfo("10 min standing with leg errors: the hip wanders up to %.3f m", farthest);
        QVERIFY(farthest < 0.05);
    }

    void trackerRefusesBadInput()
    {
        const BodyModel model;
        std::vector<Eigen::Quaterniond> a(10, Eigen::Quaterniond::Identity());
        std::vector<Eigen::Quaterniond> b(9, Eigen::Quaterniond::Identity());
        BodyTrackerNode x{1, BodyLocation::Waist, &a, {0, 0, 1}, {}};
        BodyTrackerNode y{2, BodyLocation::Back, &b, {0, 0, 1}, {}};
        QVERIFY_THROWS_EXCEPTION(Error, BodyTracker::track(model, {x, y}, 50.0));
        BodyTrackerNode twice{3, BodyLocation::Waist, &a, {0, 0, 1}, {}};
        QVERIFY_THROWS_EXCEPTION(Error, BodyTracker::track(model, {x, twice}, 50.0));
    }

    void userCorrectionTurnsTheMount()
    {
        // A pitch correction of 10 deg turns the node's mount about the segment's y axis.
        const BodyModel model;
        std::vector<Eigen::Quaterniond> track(
            5, NodePlacement::nominalMount(BodyLocation::Back, model));
        BodyTrackerNode n{9,
                          BodyLocation::Back,
                          &track,
                          NodePlacement::nominalMount(BodyLocation::Back, model).conjugate() *
                              Eigen::Vector3d::UnitZ(),
                          {0.0, 10.0, 0.0}};
        const auto mounts = BodyTracker::mounts(model, {n}, {});
        const Eigen::Quaterniond expected =
            about({0, 1, 0}, 10) * NodePlacement::nominalMount(BodyLocation::Back, model);
        QVERIFY(mounts[0].isApprox(expected, 1e-12) ||
                mounts[0].coeffs().isApprox(-expected.coeffs(), 1e-12));
    }
};

QTEST_APPLESS_MAIN(TstBody)
#include "tst_body.moc"
