// Issue 23: any set of body locations at any rate. Realistic simulated walks (ADL 4) with 3, 7,
// 13 and 15 nodes (15: every segment the body model has, head, feet and hands included, as
// Xsens MVN straps its 17 but for the shoulders) at 100 and 128 Hz
// go through synchronization, the estimator and the body step; each node drives its segment
// and no other, the pose has a frame a sample period, and the tracked joint angles match the
// truth.
#include "core/analysis/PoseEvaluation.h"
#include "core/body/NodePlacement.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/simulate/GroundTruth.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <set>

using namespace inertialab;

Q_DECLARE_METATYPE(std::vector<BodyLocation>)

namespace {

/// Twice the worst mean over these sets and seeds when written (0.52 to 0.63 deg): room for
/// another seed's walk, not for an angle that is off.
constexpr double kMeanBoundDeg = 1.5;
constexpr double kJointBoundDeg = 3.0;

} // namespace

class TstNodeSets : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;

private slots:
    void everySetGivesItsAnglesAtItsRate_data()
    {
        QTest::addColumn<std::vector<BodyLocation>>("locations");
        QTest::addColumn<double>("rateHz");
        QTest::addColumn<std::uint64_t>("seed");
        const std::vector<BodyLocation> three = {BodyLocation::Waist, BodyLocation::RightThigh,
                                                 BodyLocation::RightCalf};
        const std::vector<BodyLocation> seven(kLowerBodyLocations.begin(),
                                              kLowerBodyLocations.end());
        std::vector<BodyLocation> thirteen(kThesisBodyLocations.begin(),
                                           kThesisBodyLocations.end());
        thirteen.insert(thirteen.end(),
                        {BodyLocation::Head, BodyLocation::RightFoot, BodyLocation::LeftFoot});
        QTest::newRow("3 nodes, 128 Hz") << three << 128.0 << std::uint64_t{3};
        QTest::newRow("7 nodes, 100 Hz") << seven << 100.0 << std::uint64_t{3};
        QTest::newRow("7 nodes, 128 Hz") << seven << 128.0 << std::uint64_t{8};
        QTest::newRow("13 nodes, 128 Hz") << thirteen << 128.0 << std::uint64_t{3};
        const std::vector<BodyLocation> fifteen(kFullBodyLocations.begin(),
                                                kFullBodyLocations.end());
        QTest::newRow("15 nodes, 100 Hz") << fifteen << 100.0 << std::uint64_t{3};
        QTest::newRow("15 nodes, 128 Hz") << fifteen << 128.0 << std::uint64_t{8};
    }

    void everySetGivesItsAnglesAtItsRate()
    {
        QFETCH(std::vector<BodyLocation>, locations);
        QFETCH(double, rateHz);
        QFETCH(std::uint64_t, seed);
        SimulationOptions o;
        o.adl = 4;
        o.seed = seed;
        o.repetitions = 1;
        o.rateHz = rateHz;
        o.locations = locations;
        o.makeRealistic();
        const std::filesystem::path folder = dir_.filePath(QTest::currentDataTag()).toStdString();
        const double durationS = SessionSimulator(o).write(folder);

        // A pose a sample period, over the span every node covers.
        const ProcessedSession processed = ProcessedSession::open(folder);
        const PoseTrack& track = processed.pose({})->pose;
        QCOMPARE(track.rateHz, rateHz);
        const CalibratedStream& first = processed.requireSynced().nodes.front().stream;
        QCOMPARE(track.size(), first.size());
        QCOMPARE(first.time[1] - first.time[0], std::llround(1e9 / rateHz));
        // The span every node covers shrinks as more nodes are switched on one after another,
        // but it holds the whole walk. It starts with the last node (truth time: the first's).
        const GroundTruth truth = GroundTruth::load(folder);
        double lastStart = 0.0;
        for (const GroundTruthNode& n : truth.nodes()) {
            lastStart = std::max(lastStart, n.startTimeS);
        }
        double motionBegin = durationS;
        double motionEnd = 0.0;
        for (const GroundTruthPhase& phase : truth.phases()) {
            if (phase.label != "still") {
                motionBegin = std::min(motionBegin, phase.beginS);
                motionEnd = std::max(motionEnd, phase.endS);
            }
        }
        const double begin = lastStart + toSeconds(first.time.front());
        const double end = lastStart + toSeconds(first.time.back());
        QVERIFY(motionEnd - motionBegin > 10.0);
        QVERIFY2(begin <= motionBegin && end >= motionEnd,
                 qPrintable(QString("%1 to %2 s holds the motion's %3 to %4 s")
                                .arg(begin)
                                .arg(end)
                                .arg(motionBegin)
                                .arg(motionEnd)));

        const PoseScores scores = PoseEvaluation::evaluate(folder, {});
        std::set<Segment> driven;
        for (const BodyLocation l : locations) {
            driven.insert(NodePlacement::segmentOf(l));
        }
        for (const SegmentPoseScore& s : scores.segments) {
            QVERIFY2(s.tracked == driven.contains(s.segment), toKey(s.segment).data());
        }
        int tracked = 0;
        for (const JointAngleScore& j : scores.joints) {
            const auto [proximal, distal] = segmentsOf(j.angle);
            QCOMPARE(j.tracked, driven.contains(proximal) && driven.contains(distal));
            if (!j.tracked) {
                continue;
            }
            ++tracked;
            QVERIFY2(j.rmseDeg < kJointBoundDeg,
                     qPrintable(QString("%1: %2 deg").arg(toKey(j.angle).data()).arg(j.rmseDeg)));
        }
        QVERIFY(tracked >= 3);
        qInfo("%d tracked angles, mean RMSE %.2f deg over %zu frames", tracked,
              scores.meanJointAngleRmseDeg, scores.frames);
        QVERIFY(scores.meanJointAngleRmseDeg < kMeanBoundDeg);
    }
};

QTEST_GUILESS_MAIN(TstNodeSets)
#include "tst_node_sets.moc"
