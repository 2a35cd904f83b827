// The moving body from simulated sessions, end to end, against the simulator's truth.
#include "core/analysis/PoseEvaluation.h"
#include "core/analysis/TruthAlignedSession.h"
#include "core/body/BodyModel.h"
#include "core/body/SessionPose.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace inertialab;

namespace {

std::filesystem::path simulated(const QTemporaryDir& dir, int adl, std::uint64_t seed)
{
    SimulationOptions o;
    o.adl = adl;
    o.seed = seed;
    SessionSimulator(o).write(dir.path().toStdString());
    return dir.path().toStdString();
}

double trunkScore(const PoseScores& s)
{
    for (const SegmentPoseScore& g : s.segments) {
        if (g.segment == Segment::Trunk) {
            return g.inclinationRmseDeg;
        }
    }
    return -1;
}

} // namespace

class TstSessionPose : public QObject {
    Q_OBJECT
private slots:
    void adl10JointAnglesAgainstTheTruth()
    {
        // Issue 6's target: mean joint-angle RMSE <= 2.5 deg over the ADL 10 sequence with the
        // best estimator; the thesis's optimal beside it.
        QTemporaryDir dir;
        const auto folder = simulated(dir, 10, 31);
        SessionPoseOptions smoother;
        const PoseScores best = PoseEvaluation::evaluate(folder, smoother);
        SessionPoseOptions thesis;
        thesis.estimator = "optimal";
        const PoseScores optimal = PoseEvaluation::evaluate(folder, thesis);
        QString line;
        for (std::size_t j = 0; j < best.joints.size(); ++j) {
            line += QString("\n  %1 %2 (optimal %3)")
                        .arg(QString::fromUtf8(toKey(best.joints[j].angle).data()))
                        .arg(best.joints[j].rmseDeg, 0, 'f', 2)
                        .arg(optimal.joints[j].rmseDeg, 0, 'f', 2);
        }
        qInfo("ADL 10 seed 31, joint-angle RMSE deg, smoother:%s\n  mean %.2f (optimal %.2f)",
              qPrintable(line), best.meanJointAngleRmseDeg, optimal.meanJointAngleRmseDeg);
        QVERIFY(best.frames > 3000);
        QVERIFY(best.meanJointAngleRmseDeg < 2.5);
        QVERIFY(best.meanJointAngleRmseDeg < optimal.meanJointAngleRmseDeg);
    }

    void backNodePitchNoLongerBendsTheTrunkAfterATurn()
    {
        // Thesis 6.3.2: the back node is pitched 15 deg against the spine. Taken as strapped
        // nominally, the trunk bends backwards once the subject has turned 180 deg; calibrated
        // from standing, it does not.
        QTemporaryDir dir;
        const auto folder = simulated(dir, 4, 32);
        SessionPoseOptions calibrated;
        const double with = trunkScore(PoseEvaluation::evaluate(folder, calibrated));
        SessionPoseOptions nominal;
        nominal.estimateMounting = false;
        const double without = trunkScore(PoseEvaluation::evaluate(folder, nominal));
        qInfo("ADL 4, trunk inclination RMSE: %.2f deg calibrated from standing, %.2f deg "
              "with the nominal strap (the thesis)",
              with, without);
        QVERIFY(with < 3.0);
        QVERIFY(without > 10.0);
    }

    void calibratesWhereTheSubjectStandsNotWhereItStarts()
    {
        // ADL 1 starts lying: the mounts come from the first time everyone stands still.
        // ADL 3 never stands: the trunk is calibrated sitting upright, the thighs (level while
        // sitting) keep their nominal straps, and the session says so.
        QTemporaryDir lying;
        const auto a1 = simulated(lying, 1, 34);
        const TruthAlignedSession s1 = TruthAlignedSession::open(a1);
        const SessionPose p1 = SessionPose::run(s1.synced, s1.manifest, {});
        for (const auto& w : p1.standing) {
            QVERIFY(w && w->first > 0);
        }
        QVERIFY(p1.warnings.empty());
        const PoseScores scores = PoseEvaluation::evaluate(a1, {});
        qInfo("ADL 1 (starts lying): mean joint-angle RMSE %.2f deg", scores.meanJointAngleRmseDeg);
        QVERIFY(scores.meanJointAngleRmseDeg < 2.5);

        QTemporaryDir sitting;
        const auto a3 = simulated(sitting, 3, 34);
        const TruthAlignedSession s3 = TruthAlignedSession::open(a3);
        const SessionPose p3 = SessionPose::run(s3.synced, s3.manifest, {});
        for (std::size_t k = 0; k < p3.nodeIds.size(); ++k) {
            const BodyLocation l = s3.synced.report.nodes[k].location;
            if (l == BodyLocation::Back || l == BodyLocation::Waist) {
                QVERIFY(p3.standing[k].has_value());
            }
            if (l == BodyLocation::RightThigh || l == BodyLocation::LeftThigh) {
                QVERIFY(!p3.standing[k].has_value());
            }
        }
        QVERIFY(!p3.warnings.empty());
        QVERIFY(p3.warnings.front().find("nominal strap") != std::string::npos);
    }

    void headingsStayTogetherOverTenMinutesOfWalking()
    {
        // ADL 4 thirty-one times (10 minutes of walking and turning): without a magnetometer
        // the segments' headings drift apart by degrees per minute; held together across the
        // joints they do not.
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 4;
        o.seed = 35;
        o.repetitions = 31;
        SessionSimulator(o).write(dir.path().toStdString());
        SessionPoseOptions held;
        SessionPoseOptions free;
        free.hingeHeading = false;
        const PoseScores with = PoseEvaluation::evaluate(dir.path().toStdString(), held);
        const PoseScores without = PoseEvaluation::evaluate(dir.path().toStdString(), free);
        QCOMPARE(with.relativeHeading.size(), std::size_t(7));
        double worstWith = 0;
        double worstWithout = 0;
        QString line;
        for (std::size_t k = 0; k < with.relativeHeading.size(); ++k) {
            const RelativeHeadingScore& a = with.relativeHeading[k];
            const RelativeHeadingScore& b = without.relativeHeading[k];
            line += QString("\n  %1 - %2: %3 deg/min held, %4 free")
                        .arg(QString::fromUtf8(toKey(a.proximal).data()))
                        .arg(QString::fromUtf8(toKey(a.distal).data()))
                        .arg(a.driftDegPerMin, 0, 'f', 2)
                        .arg(b.driftDegPerMin, 0, 'f', 2);
            worstWith = std::max(worstWith, std::abs(a.driftDegPerMin));
            worstWithout = std::max(worstWithout, std::abs(b.driftDegPerMin));
        }
        qInfo("10 min of walking, relative heading drift:%s\n  joint angles %.2f deg held, "
              "%.2f free",
              qPrintable(line), with.meanJointAngleRmseDeg, without.meanJointAngleRmseDeg);
        QVERIFY(worstWith < 2.0);
        QVERIFY(worstWithout > 4.0);
        QVERIFY(with.meanJointAngleRmseDeg < without.meanJointAngleRmseDeg);
        QVERIFY(with.meanJointAngleRmseDeg < 2.5);
    }

    void motionCaptureClipsAgainstTheTruth_data()
    {
        QTest::addColumn<QString>("clip");
        QTest::newRow("111_10 get up from chair") << "111_10.bvh";
        QTest::newRow("115_06 pick up a box") << "115_06.bvh";
    }
    void motionCaptureClipsAgainstTheTruth()
    {
        // Real human motion (CMU) through the simulator, five repetitions from standing:
        // issue 6's accuracy for CMU-driven sessions, smoother beside the thesis's optimal.
        QFETCH(QString, clip);
        QTemporaryDir dir;
        SimulationOptions o;
        if (qEnvironmentVariableIsEmpty("INERTIALAB_CMU_DIR")) {
            QSKIP("INERTIALAB_CMU_DIR is not set (ctest sets it)");
        }
        o.bvh = qEnvironmentVariable("INERTIALAB_CMU_DIR").toStdString() + "/" + clip.toStdString();
        o.seed = 5;
        SessionSimulator(o).write(dir.path().toStdString());
        const PoseScores best = PoseEvaluation::evaluate(dir.path().toStdString(), {});
        SessionPoseOptions thesis;
        thesis.estimator = "optimal";
        const PoseScores optimal = PoseEvaluation::evaluate(dir.path().toStdString(), thesis);
        qInfo("%s: mean joint-angle RMSE %.2f deg (optimal %.2f), trunk inclination %.2f",
              qPrintable(clip), best.meanJointAngleRmseDeg, optimal.meanJointAngleRmseDeg,
              trunkScore(best));
        QVERIFY(best.meanJointAngleRmseDeg < 2.5); // 0.40-1.05 measured over seeds 1-3
        QVERIFY(best.meanJointAngleRmseDeg < optimal.meanJointAngleRmseDeg);
    }

    void retrackingWithACorrectionIsRunningWithIt()
    {
        // The mounting panel's path: the body step again on the same node orientations with a
        // user correction gives what a full run with that correction gives; in thesis mode
        // (nominal straps) the corrections move the tracks' start, so it runs in full.
        QTemporaryDir dir;
        const auto folder = simulated(dir, 6, 34);
        const TruthAlignedSession a = TruthAlignedSession::open(folder);
        const SessionPose first = SessionPose::run(a.synced, a.manifest, {});
        for (const bool thesis : {false, true}) {
            SessionPoseOptions corrected;
            corrected.estimateMounting = !thesis;
            corrected.corrections[9] = MountingCorrection{2.0, -7.5, 4.0}; // the back node
            const SessionPose full = SessionPose::run(a.synced, a.manifest, corrected);
            const SessionPose again =
                SessionPose::retrack(first, "smoother", a.synced, a.manifest, corrected);
            double worst = 0;
            for (std::size_t i = 0; i < full.pose.size(); ++i) {
                for (Segment s : kAllSegments) {
                    worst = std::max(worst,
                                     full.pose.poses[i][s].angularDistance(again.pose.poses[i][s]));
                }
            }
            QVERIFY2(worst < 1e-12, qPrintable(QString::number(worst)));
            // And the correction did turn the trunk.
            const double turned = first.pose.poses[1000][Segment::Trunk].angularDistance(
                again.pose.poses[1000][Segment::Trunk]);
            QVERIFY2(turned > 0.05, qPrintable(QString::number(turned)));
        }
    }

    void theBodyStaysOnItsFloorOverTenMinutes_data()
    {
        QTest::addColumn<int>("adl");
        QTest::addColumn<int>("seed");
        QTest::addColumn<int>("repetitions");
        // Issue 21: walking and turning (ADL 4) 31 times sank the avatar to its head by 9:59.
        QTest::newRow("ADL 4, 10 min, seed 3") << 4 << 3 << 31;
        QTest::newRow("ADL 4, 10 min, seed 41") << 4 << 41 << 31;
        QTest::newRow("ADL 1 (lying to standing), 3 times, seed 5") << 1 << 5 << 3;
    }

    void theBodyStaysOnItsFloorOverTenMinutes()
    {
        // With foot contact the lowest point of the body (a foot's sole: flat under its
        // ankle; any joint when lying) stays on the floor, within a few cm, however long the
        // session: the vertical is held by the floor, not integrated from the legs.
        QFETCH(int, adl);
        QFETCH(int, seed);
        QFETCH(int, repetitions);
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = adl;
        o.seed = static_cast<std::uint64_t>(seed);
        o.repetitions = repetitions;
        SessionSimulator(o).write(dir.path().toStdString());
        const TruthAlignedSession a = TruthAlignedSession::open(dir.path().toStdString());
        SessionPoseOptions feet;
        feet.root = RootMotion::FootContact;
        const PoseTrack track = SessionPose::run(a.synced, a.manifest, feet).pose;
        const BodyModel model(a.manifest.segmentLengths);
        const auto perMinute = static_cast<std::size_t>(60.0 * track.rateHz);
        double lowest = 1e9;
        double highest = -1e9;
        QString minutes;
        double minuteLow = 1e9;
        double firstMinuteLow = 0;
        double lastMinuteLow = 0;
        for (std::size_t i = 0; i < track.size(); ++i) {
            const auto joints = model.jointPositions(track.poses[i]);
            double low = 1e9;
            for (Segment s : kAllSegments) {
                const bool foot = s == Segment::RightFoot || s == Segment::LeftFoot;
                low = std::min(low, joints[index(s)].z() - (foot ? BodyModel::kAnkleHeight : 0.0));
            }
            lowest = std::min(lowest, low);
            highest = std::max(highest, low);
            minuteLow = std::min(minuteLow, low);
            if ((i + 1) % perMinute == 0 || i + 1 == track.size()) {
                minutes += QString(" %1").arg(minuteLow * 100.0, 0, 'f', 1);
                firstMinuteLow = i + 1 == perMinute ? minuteLow : firstMinuteLow;
                lastMinuteLow = minuteLow;
                minuteLow = 1e9;
            }
        }
        qInfo("%.1f min; the body's lowest point per minute, cm:%s; over all %.1f to %.1f cm",
              static_cast<double>(track.size()) / track.rateHz / 60.0, qPrintable(minutes),
              lowest * 100.0, highest * 100.0);
        QVERIFY2(lowest > -0.08, qPrintable(QString::number(lowest)));
        QVERIFY2(highest < 0.05, qPrintable(QString::number(highest)));
        // And it does not drift: the last minute's lowest point is the first's.
        QVERIFY2(std::abs(lastMinuteLow - firstMinuteLow) < 0.02, qPrintable(minutes));
    }

    void footContactMovesTheHipAndFixedHipDoesNot()
    {
        // The simulator's walking moves the hip by itself and lets the feet slide (its stance
        // toe moves up to 0.3 m), so foot contact cannot follow its truth; what holds is that
        // the hip moves with foot contact and never without (tst_body checks the distance on
        // a planted gait).
        QTemporaryDir dir;
        const auto folder = simulated(dir, 4, 33);
        const TruthAlignedSession a = TruthAlignedSession::open(folder);
        SessionPoseOptions feet;
        feet.root = RootMotion::FootContact;
        const PoseTrack walk = SessionPose::run(a.synced, a.manifest, feet).pose;
        const PoseTrack fixed = SessionPose::run(a.synced, a.manifest, {}).pose;
        double farthest = 0;
        for (std::size_t i = 0; i < walk.size(); ++i) {
            farthest =
                std::max(farthest, (walk.poses[i].root - walk.poses.front().root).head<2>().norm());
            QVERIFY((fixed.poses[i].root - fixed.poses.front().root).norm() < 1e-12);
        }
        qInfo("ADL 4 with foot contact: the hip travels %.2f m", farthest);
        QVERIFY(farthest > 0.5);
    }
};

QTEST_APPLESS_MAIN(TstSessionPose)
#include "tst_session_pose.moc"
