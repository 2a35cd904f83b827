// The moving body from simulated sessions, end to end, against the simulator's truth.
#include "core/analysis/PoseEvaluation.h"
#include "core/analysis/TruthAlignedSession.h"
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
