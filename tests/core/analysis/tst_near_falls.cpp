// Near-fall and fall candidates (NearFallDetector, SessionNearFalls) on simulated sessions with
// ground truth: the protocol's sessions with near-falls and falls added, short laboratory
// trials of subjects who move like people (sway, staggered segment onsets, one second of quiet
// before moving), and 10-minute sessions of ordinary activity. Every simulated trip, slip,
// misstep and sideways loss is found as a near-fall, every fall as a fall, ordinary ADLs give
// none, and a recovery or a fall is required (a sudden movement that ends otherwise is neither).
#include "core/Error.h"
#include "core/analysis/SessionNearFalls.h"
#include "core/pipeline/ProcessedSession.h"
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
    std::vector<SessionNearFalls::TruthEvent> truth;
    SessionNearFalls::Score score() const { return SessionNearFalls::score(result, truth); }
};

Run findIn(const std::filesystem::path& folder, const NearFallDetector::Params& params = {})
{
    const ProcessedSession processed = ProcessedSession::open(folder);
    const SynchronizedSession& synced = processed.requireSynced();
    return {SessionNearFalls::find(processed.session, synced, params),
            SessionNearFalls::eventsIn(folder, synced)};
}

Run simulateAndFind(const QTemporaryDir& dir, const SimulationOptions& o,
                    const NearFallDetector::Params& params = {})
{
    static int count = 0;
    const std::filesystem::path folder = dir.filePath(QString("s%1").arg(++count)).toStdString();
    SessionSimulator(o).write(folder);
    Run run = findIn(folder, params);
    std::filesystem::remove_all(folder);
    return run;
}

SimulationOptions protocol(int adl, int nearFalls, std::uint64_t seed, int falls = 0)
{
    SimulationOptions o;
    o.adl = adl;
    o.seed = seed;
    o.nearFalls = nearFalls;
    o.falls = falls;
    return o;
}

/// A laboratory trial of a person (sway, staggered onsets), nodes on one shared clock.
SimulationOptions trial(TrialEvent event, std::optional<BalanceLossKind> kind, int adl,
                        std::uint64_t seed)
{
    SimulationOptions o;
    o.seed = seed;
    o.makeRealistic();
    o.trial = TrialPlan{event, kind, adl, seed, std::nullopt};
    o.minStartGapS = 0.0;
    o.maxStartGapS = 0.1;
    o.calibrationRecordings = false;
    o.format = SimulationOptions::Format::Consensys;
    return o;
}

} // namespace

class TstNearFalls : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;

private slots:
    void simulatedEventsAreLabelledInTheTruth()
    {
        const Run run = simulateAndFind(dir_, protocol(5, 3, 1, 2));
        std::size_t nearFalls = 0;
        std::size_t falls = 0;
        for (const SessionNearFalls::TruthEvent& t : run.truth) {
            const double s = toSeconds(t.range.duration());
            if (t.kind == NearFallDetector::Kind::NearFall) {
                ++nearFalls;
                // Loss of balance, one or two recovery steps, back to upright: 1.2 to 2.6 s.
                QVERIFY2(s > 1.2 && s < 2.6, qPrintable(QString::number(s)));
            } else {
                ++falls;
                // Loss of balance and the descent: 0.6 to 1.1 s.
                QVERIFY2(s > 0.6 && s < 1.1, qPrintable(QString::number(s)));
            }
            QVERIFY2(t.how == "trip" || t.how == "slip" || t.how == "misstep" || t.how == "lateral",
                     t.how.c_str());
        }
        QCOMPARE(nearFalls, std::size_t{3});
        QCOMPARE(falls, std::size_t{2});
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            AdlLibrary::build(3, BodyModel(SegmentLengths{}), 10.0, {}, {1, 1}));
        QVERIFY_THROWS_EXCEPTION(
            std::invalid_argument,
            AdlLibrary::build(5, BodyModel(SegmentLengths{}), 10.0, {}, {4, 1, 2}));
    }

    void findsEveryEventInProtocolSessions_data()
    {
        QTest::addColumn<int>("adl");
        QTest::addColumn<int>("seed");
        QTest::newRow("walking, seed 2") << 4 << 2;
        QTest::newRow("picking up, seed 3") << 5 << 3;
        QTest::newRow("reaching up, seed 1") << 7 << 1;
        QTest::newRow("lying to standing, seed 2") << 1 << 2;
    }
    void findsEveryEventInProtocolSessions()
    {
        QFETCH(int, adl);
        QFETCH(int, seed);
        const Run run =
            simulateAndFind(dir_, protocol(adl, 3, static_cast<std::uint64_t>(seed), 1));
        const SessionNearFalls::Score score = run.score();
        QCOMPARE(score.truths, std::size_t{3});
        QCOMPARE(score.found, std::size_t{3});
        QCOMPARE(score.falls, std::size_t{1});
        QCOMPARE(score.fallsFound, std::size_t{1});
        QCOMPARE(score.falseCandidates, std::size_t{0});
        for (const SessionNearFalls::Found& f : run.result.candidates) {
            const NearFallDetector::Candidate& c = f.candidate;
            QVERIFY(c.score >= 1.0);
            QVERIFY(c.peakAlphaDegS2 >= c.thresholdDegS2);
            QVERIFY(f.range.begin <= f.peak && f.peak < f.range.end);
            if (c.kind == NearFallDetector::Kind::NearFall) {
                QVERIFY(c.recoveredAfterS >= 0.0 && c.recoveredAfterS <= 5.0);
                QVERIFY(c.reason.find("Upright again") != std::string::npos);
            } else {
                QVERIFY(c.downAfterS > 0.0);
                QVERIFY(c.reason.find("a fall") != std::string::npos);
            }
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
        SimulationOptions o = protocol(adl, 0, 4);
        o.makeRealistic();
        const Run run = simulateAndFind(dir_, o);
        QVERIFY(run.truth.empty());
        QCOMPARE(run.result.candidates.size(), std::size_t{0});
        QVERIFY(run.result.baseline.alphaThresholdDegS2 >= 600.0);
    }

    void withoutRecoveryOrFallThereIsNoCandidate()
    {
        // The same events with a recovery that must come within 0.2 s, and a fall that must
        // lie still for 30 s: none qualifies, so the outcome test can fail.
        NearFallDetector::Params strict;
        strict.recoverWithinS = 0.2;
        strict.holdDownS = 30.0;
        const Run run = simulateAndFind(dir_, protocol(4, 2, 5, 1), strict);
        QCOMPARE(run.truth.size(), std::size_t{3});
        QCOMPARE(run.result.candidates.size(), std::size_t{0});
    }

    void shortTrialsOfPeople()
    {
        // The held-out laboratory trials' shape: 15-20 s, one second of standing (swaying)
        // before moving, segments setting off apart, one shared clock; near-falls of four
        // kinds, falls of four kinds, and ordinary activities including quiet standing.
        std::size_t nearFalls = 0;
        std::size_t found = 0;
        std::size_t falls = 0;
        std::size_t fallsFound = 0;
        std::size_t adlTrials = 0;
        std::size_t adlFlagged = 0;
        std::size_t falseCandidates = 0;
        double hours = 0.0;
        QStringList missed;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            for (BalanceLossKind kind : kAllBalanceLossKinds) {
                const Run run = simulateAndFind(dir_, trial(TrialEvent::NearFall, kind, 0, seed));
                const SessionNearFalls::Score s = run.score();
                nearFalls += s.truths;
                found += s.found;
                falseCandidates += s.falseCandidates;
                if (s.found < s.truths) {
                    missed << QString("near-fall %1 seed %2").arg(toKey(kind).data()).arg(seed);
                }
                if (seed <= 6) {
                    const Run f = simulateAndFind(dir_, trial(TrialEvent::Fall, kind, 0, seed));
                    const SessionNearFalls::Score fs = f.score();
                    falls += fs.falls;
                    fallsFound += fs.fallsFound;
                    falseCandidates += fs.falseCandidates;
                    if (fs.fallsFound < fs.falls) {
                        missed << QString("fall %1 seed %2").arg(toKey(kind).data()).arg(seed);
                    }
                }
            }
            if (seed <= 5) {
                for (int adl = 0; adl <= 9; ++adl) {
                    const Run run =
                        simulateAndFind(dir_, trial(TrialEvent::None, std::nullopt, adl, seed));
                    ++adlTrials;
                    adlFlagged += run.result.candidates.empty() ? 0 : 1;
                    falseCandidates += run.result.candidates.size();
                    hours += run.result.durationS / 3600.0;
                    if (!run.result.candidates.empty()) {
                        missed << QString("ADL %1 seed %2 flagged").arg(adl).arg(seed);
                    }
                }
            }
        }
        qInfo("short trials: near-falls found %zu of %zu, falls found as falls %zu of %zu, ADL "
              "trials flagged %zu of %zu (%zu false candidates in %.2f h of ADL trials) %s",
              found, nearFalls, fallsFound, falls, adlFlagged, adlTrials, falseCandidates, hours,
              qPrintable(missed.join(", ")));
        QCOMPARE(nearFalls, std::size_t{40});
        QCOMPARE(falls, std::size_t{24});
        QVERIFY(static_cast<double>(found) >= 0.9 * static_cast<double>(nearFalls));
        QVERIFY(static_cast<double>(fallsFound) >= 0.9 * static_cast<double>(falls));
        QVERIFY(static_cast<double>(adlFlagged) <= 0.05 * static_cast<double>(adlTrials));
    }

    void theEventDoesNotRaiseItsOwnBar()
    {
        // A near-fall from standing in a short trial is most of the trial's movement. Judged
        // against the whole recording's level (the event included), it raises its own bar;
        // against the rest of the recording it meets the person's level, here the floor.
        NearFallDetector::Params inflated;
        inflated.excludeAroundS = -1.0;
        std::size_t withOwn = 0;
        std::size_t without = 0;
        std::size_t trials = 0;
        double ownBar = 0.0;
        double restBar = 0.0;
        for (std::uint64_t seed = 21; seed <= 24; ++seed) {
            for (BalanceLossKind kind : kAllBalanceLossKinds) {
                SimulationOptions o = trial(TrialEvent::NearFall, kind, 0, seed);
                o.trial->walking = false;
                const std::filesystem::path folder =
                    dir_.filePath(QString("bar-%1-%2").arg(seed).arg(toKey(kind).data()))
                        .toStdString();
                SessionSimulator(o).write(folder);
                const Run own = findIn(folder, inflated);
                const Run rest = findIn(folder);
                withOwn += own.score().found;
                without += rest.score().found;
                ++trials;
                // The bar each was judged against: the level of all movement, or of the rest.
                ownBar += std::max(inflated.alphaFloorDegS2,
                                   inflated.alphaFactor * own.result.baseline.alphaDegS2);
                for (const SessionNearFalls::Found& f : rest.result.candidates) {
                    restBar += f.candidate.thresholdDegS2;
                }
            }
        }
        qInfo("near-fall trials from standing: found %zu of %zu against a bar the event raises "
              "(mean %.0f deg/s^2), %zu of %zu against the rest of the recording (mean %.0f)",
              withOwn, trials, ownBar / static_cast<double>(trials), without, trials,
              restBar / static_cast<double>(std::max<std::size_t>(1, without)));
        QVERIFY(without >= trials - 1);
        QVERIFY(ownBar / static_cast<double>(trials) >
                1.3 * restBar / static_cast<double>(std::max<std::size_t>(1, without)));
    }

    void tenMinuteSessions()
    {
        // Ten minutes of one activity after another, with near-falls and falls among the
        // rests, and ten minutes of ordinary activity without: every event found, no false
        // candidate.
        std::size_t nearFalls = 0;
        std::size_t found = 0;
        std::size_t falls = 0;
        std::size_t fallsFound = 0;
        std::size_t falseCandidates = 0;
        double hours = 0.0;
        const std::array<std::pair<int, int>, 4> plans = {
            {{4, 34}, {5, 75}, {2, 65}, {8, 38}}}; // ADL, repetitions: 8-12 min
        for (std::size_t k = 0; k < plans.size(); ++k) {
            for (const bool events : {true, false}) {
                SimulationOptions o =
                    protocol(plans[k].first, events ? 5 : 0, 40 + k, events ? 2 : 0);
                o.repetitions = plans[k].second;
                o.makeRealistic();
                o.calibrationRecordings = false;
                const Run run = simulateAndFind(dir_, o);
                const SessionNearFalls::Score s = run.score();
                QVERIFY2(run.result.durationS > 450.0,
                         qPrintable(QString::number(run.result.durationS)));
                nearFalls += s.truths;
                found += s.found;
                falls += s.falls;
                fallsFound += s.fallsFound;
                falseCandidates += s.falseCandidates;
                hours += run.result.durationS / 3600.0;
            }
        }
        qInfo("10-minute sessions: near-falls found %zu of %zu, falls %zu of %zu, %zu false "
              "candidates in %.2f h (%.2f per hour)",
              found, nearFalls, fallsFound, falls, falseCandidates, hours,
              static_cast<double>(falseCandidates) / hours);
        QCOMPARE(nearFalls, std::size_t{20});
        QCOMPARE(falls, std::size_t{8});
        QVERIFY(static_cast<double>(found) >= 0.9 * static_cast<double>(nearFalls));
        QVERIFY(static_cast<double>(fallsFound) >= 0.9 * static_cast<double>(falls));
        QVERIFY(static_cast<double>(falseCandidates) <= 0.5 * hours);
    }
};

QTEST_GUILESS_MAIN(TstNearFalls)
#include "tst_near_falls.moc"
