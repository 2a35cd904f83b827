// Near-fall candidates (NearFallDetector, SessionNearFalls) on simulated sessions with ground
// truth: every simulated trip and slip is found, ordinary ADLs give no candidates, and a
// recovery is required (lying down after a sudden movement is not a near-fall).
#include "core/Error.h"
#include "core/analysis/SessionNearFalls.h"
#include "core/session/Session.h"
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/SessionSimulator.h"
#include "core/sync/SessionSynchronizer.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace inertialab;

namespace {

struct Run {
    SessionNearFalls::Result result;
    std::vector<TimeRange> truth;
};

Run simulateAndFind(const QTemporaryDir& dir, int adl, int nearFalls, std::uint64_t seed,
                    const NearFallDetector::Params& params = {})
{
    SimulationOptions o;
    o.adl = adl;
    o.seed = seed;
    o.nearFalls = nearFalls;
    const std::filesystem::path folder =
        dir.filePath(QString("adl%1-nf%2-seed%3").arg(adl).arg(nearFalls).arg(seed)).toStdString();
    SessionSimulator(o).write(folder);
    const Session session = Session::open(folder);
    const SynchronizedSession synced =
        SessionSynchronizer({}, 50.0).run(SessionSynchronizer::inputsOf(session));
    return {SessionNearFalls::find(session, synced, params),
            SessionNearFalls::truthIn(folder, synced)};
}

} // namespace

class TstNearFalls : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;

private slots:
    void simulatedNearFallsAreLabelledInTheTruth()
    {
        const Run run = simulateAndFind(dir_, 5, 3, 1);
        QCOMPARE(run.truth.size(), std::size_t{3});
        for (const TimeRange& t : run.truth) {
            // Loss of balance, recovery step, back to upright: 1.5 to 2.5 s.
            QVERIFY2(toSeconds(t.duration()) > 1.4 && toSeconds(t.duration()) < 2.5,
                     qPrintable(QString::number(toSeconds(t.duration()))));
        }
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            AdlLibrary::build(3, BodyModel(SegmentLengths{}), 10.0, {}, {1, 1}));
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            AdlLibrary::build(5, BodyModel(SegmentLengths{}), 10.0, {}, {6, 1}));
    }

    void findsEveryNearFall_data()
    {
        QTest::addColumn<int>("adl");
        QTest::addColumn<int>("seed");
        QTest::newRow("walking, seed 2") << 4 << 2;
        QTest::newRow("picking up, seed 3") << 5 << 3;
        QTest::newRow("reaching up, seed 1") << 7 << 1;
        QTest::newRow("lying to standing, seed 2") << 1 << 2;
    }
    void findsEveryNearFall()
    {
        QFETCH(int, adl);
        QFETCH(int, seed);
        const Run run = simulateAndFind(dir_, adl, 3, static_cast<std::uint64_t>(seed));
        const SessionNearFalls::Score score = SessionNearFalls::score(run.result, run.truth);
        QCOMPARE(score.truths, std::size_t{3});
        QCOMPARE(score.found, std::size_t{3});
        QCOMPARE(score.falseCandidates, std::size_t{0});
        for (const SessionNearFalls::Found& f : run.result.candidates) {
            QVERIFY(f.candidate.score >= 1.0);
            QVERIFY(f.candidate.recoveredAfterS > 0.0 && f.candidate.recoveredAfterS <= 3.0);
            QVERIFY(f.range.begin <= f.peak && f.peak < f.range.end);
            QVERIFY(f.candidate.reason.find("Upright again") != std::string::npos);
        }
    }

    void ordinaryAdlsGiveNoCandidates_data()
    {
        QTest::addColumn<int>("adl");
        for (int adl = 1; adl <= AdlLibrary::kCount; ++adl) {
            QTest::newRow(qPrintable(QString("ADL %1").arg(adl))) << adl;
        }
    }
    void ordinaryAdlsGiveNoCandidates()
    {
        QFETCH(int, adl);
        const Run run = simulateAndFind(dir_, adl, 0, 4);
        QVERIFY(run.truth.empty());
        QCOMPARE(run.result.candidates.size(), std::size_t{0});
        QVERIFY(run.result.baseline.alphaThresholdDegS2 >= 600.0);
    }

    void withoutRecoveryThereIsNoCandidate()
    {
        // The same trips with a recovery that must come within 0.2 s: none qualifies, so the
        // recovery test can fail.
        NearFallDetector::Params strict;
        strict.recoverWithinS = 0.2;
        const Run run = simulateAndFind(dir_, 4, 2, 5, strict);
        QCOMPARE(run.truth.size(), std::size_t{2});
        QCOMPARE(run.result.candidates.size(), std::size_t{0});
    }
};

QTEST_GUILESS_MAIN(TstNearFalls)
#include "tst_near_falls.moc"
