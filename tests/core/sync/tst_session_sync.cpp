// Whole-session synchronization (thesis 6.1) against simulated sessions whose true start delays,
// motion starts, dropped samples, clocks and biases are known.
#include "core/Error.h"
#include "core/calibration/NodeCalibration.h"
#include "core/calibration/StreamCalibrator.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/Session.h"
#include "core/simulate/SessionSimulator.h"
#include "core/sync/SessionSynchronizer.h"
#include "core/sync/SlotGrid.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <thread>

using namespace inertialab;

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// A simulated session in memory: what the nodes logged and what really happened.
struct Simulated {
    std::vector<SimulatedNode> nodes;
    std::vector<SyncInput> inputs;
    std::vector<std::int64_t> startDelay;      ///< slots after the first-started node
    std::vector<Eigen::Vector3d> restBiasRadS; ///< what each node reads at rest, no noise
};

SimulationOptions optionsFor(int adl, std::uint64_t seed)
{
    SimulationOptions o;
    o.adl = adl;
    o.seed = seed;
    o.calibrationRecordings = false; // factory calibration: zero levels off by a few deg/s
    return o;
}

Simulated simulate(const SimulationOptions& options,
                   const std::function<void(std::vector<SimulatedNode>&)>& tweak = {})
{
    const SessionSimulator sim(options);
    Simulated s;
    s.nodes = sim.plan();
    if (tweak) {
        tweak(s.nodes);
    }
    for (const SimulatedNode& n : s.nodes) {
        // At rest the node reads its true zero level plus its turn-on bias, here through the
        // factory calibration (eq 5.2): the zero error compensation has to find this.
        const NodeErrorModel& e = n.errors;
        const Eigen::Vector3d turnOnDegS = e.gyroBiasRadS() * kDegPerRad;
        Eigen::Vector3d bias;
        for (int a = 0; a < 3; ++a) {
            bias[a] = (e.gyroZero[a] + turnOnDegS[a] * e.gyroCountsPerDegS[a] -
                       NodeCalibration::kFactoryGyroZero) /
                      NodeCalibration::kFactoryGyroCountsPerDegS;
        }
        s.restBiasRadS.emplace_back(bias / kDegPerRad);
    }
    const auto motion = sim.makeMotion(SessionSimulator::leadInS(s.nodes));
    sim.record(*motion, s.nodes);
    std::int64_t first = INT64_MAX;
    for (const SimulatedNode& n : s.nodes) {
        first = std::min(first, n.clock.firstSlot());
    }
    for (const SimulatedNode& n : s.nodes) {
        s.startDelay.push_back(n.clock.firstSlot() - first);
        SyncInput in;
        in.id = n.id;
        in.location = n.location;
        in.file = "nodes/node" + std::to_string(n.id) + ".csv";
        in.stream = StreamCalibrator::apply(n.raw, NodeCalibration::factory());
        in.firstCounter = n.raw.counter.front();
        s.inputs.push_back(std::move(in));
    }
    return s;
}

/// Tallies over many sessions.
struct Tally {
    std::size_t nodes = 0;
    std::size_t exact = 0;
    std::size_t offByOne = 0;
    std::size_t worse = 0;
    std::size_t onsetWithin2 = 0;
    double worstResidualDegS = 0.0;
    double sumSquaresDegS = 0.0; ///< of the residual per node and axis
    std::size_t axesOver005 = 0; ///< node axes with a residual above 0.05 deg/s
    std::vector<std::string> failures;

    void add(const Tally& o)
    {
        nodes += o.nodes;
        exact += o.exact;
        offByOne += o.offByOne;
        worse += o.worse;
        onsetWithin2 += o.onsetWithin2;
        worstResidualDegS = std::max(worstResidualDegS, o.worstResidualDegS);
        sumSquaresDegS += o.sumSquaresDegS;
        axesOver005 += o.axesOver005;
        failures.insert(failures.end(), o.failures.begin(), o.failures.end());
    }
};

Tally syncAndScore(int adl, std::uint64_t seed)
{
    Simulated s = simulate(optionsFor(adl, seed));
    Tally t;
    SynchronizedSession out;
    try {
        out = SessionSynchronizer().run(std::move(s.inputs));
    } catch (const Error& e) {
        t.nodes = s.nodes.size();
        t.worse = t.nodes;
        t.failures.push_back("ADL " + std::to_string(adl) + " seed " + std::to_string(seed) + ": " +
                             e.what());
        return t;
    }
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
        const NodeSyncReport& r = out.report.nodes[i];
        const std::int64_t off = r.delaySamples - s.startDelay[i];
        ++t.nodes;
        t.exact += off == 0 ? 1 : 0;
        t.offByOne += std::llabs(off) == 1 ? 1 : 0;
        t.worse += std::llabs(off) > 1 ? 1 : 0;
        const std::int64_t onsetOff = static_cast<std::int64_t>(r.motionStartSample) -
                                      SessionSimulator::motionStartSample(s.nodes[i]);
        t.onsetWithin2 += std::llabs(onsetOff) <= 2 ? 1 : 0;
        if (off != 0 || std::llabs(onsetOff) > 2) {
            t.failures.push_back("ADL " + std::to_string(adl) + " seed " + std::to_string(seed) +
                                 " node " + std::to_string(r.id) + ": delay off by " +
                                 std::to_string(off) + ", motion start off by " +
                                 std::to_string(onsetOff));
        }
        // What compensation leaves: the offset it subtracts against the node's true resting
        // reading (the noise averaged over the window, and the bias's slow walk).
        const Eigen::Vector3d residual = (r.zeroError.offset - s.restBiasRadS[i]) * kDegPerRad;
        t.worstResidualDegS = std::max(t.worstResidualDegS, residual.cwiseAbs().maxCoeff());
        t.sumSquaresDegS += residual.squaredNorm();
        t.axesOver005 += static_cast<std::size_t>((residual.array().abs() > 0.05).count());
    }
    return t;
}

#if defined(__SANITIZE_ADDRESS__)
constexpr std::uint64_t kSeeds = 10; // the sanitizer build checks memory, not statistics
#else
constexpr std::uint64_t kSeeds = 200;
#endif

/// A still node: noise around its bias, never moving.
CalibratedStream stillStream(std::size_t n)
{
    CalibratedStream s;
    for (std::size_t k = 0; k < n; ++k) {
        s.time.push_back(static_cast<TimeNs>(k) * 20'000'000);
        s.acc.emplace_back(0, 0, 9.81);
        const double wiggle = (k % 7 == 0 ? 0.3 : -0.05) / kDegPerRad;
        s.gyr.emplace_back(0.002 + wiggle, -0.003, 0.001);
    }
    return s;
}

} // namespace

class TstSessionSync : public QObject {
    Q_OBJECT
private slots:
    void delaysExactOverSeeds_data()
    {
        QTest::addColumn<int>("adl");
        for (int adl = 1; adl <= 10; ++adl) {
            QTest::newRow(qPrintable(QString("ADL %1").arg(adl))) << adl;
        }
    }
    void delaysExactOverSeeds()
    {
        QFETCH(int, adl);
        // Two workers: sessions are independent.
        Tally total;
        std::vector<Tally> part(2);
        std::vector<std::thread> workers;
        for (std::size_t w = 0; w < part.size(); ++w) {
            workers.emplace_back([&, w] {
                for (std::uint64_t seed = 1 + w; seed <= kSeeds; seed += part.size()) {
                    part[w].add(syncAndScore(adl, seed * 7919 + static_cast<std::uint64_t>(adl)));
                }
            });
        }
        for (std::thread& t : workers) {
            t.join();
        }
        for (const Tally& p : part) {
            total.add(p);
        }
        qInfo("ADL %d, %llu seeds, %zu nodes: delays exact %zu, off by 1 %zu, worse %zu; motion "
              "start within 2 samples %zu; residual zero error RMS %.4f deg/s, worst %.4f, "
              "%zu of %zu node axes above 0.05",
              adl, static_cast<unsigned long long>(kSeeds), total.nodes, total.exact,
              total.offByOne, total.worse, total.onsetWithin2,
              std::sqrt(total.sumSquaresDegS / static_cast<double>(3 * total.nodes)),
              total.worstResidualDegS, total.axesOver005, 3 * total.nodes);
        for (std::size_t i = 0; i < std::min<std::size_t>(5, total.failures.size()); ++i) {
            qInfo("  %s", total.failures[i].c_str());
        }
        QVERIFY(total.nodes == kSeeds * 10);
        QVERIFY2(100 * total.exact >= 99 * total.nodes, "fewer than 99 % of delays exact");
        QCOMPARE(total.worse, std::size_t(0));
        QCOMPARE(total.onsetWithin2, total.nodes);
        // The offset is the tilt-corrected slope over the quiet time before the motion: 0.29
        // deg/s of noise over the last-started node's 6 s leaves ~0.019 deg/s (1 sigma), so a
        // few in a thousand node axes pass 0.05 by chance. A plain mean (the thesis's, before
        // issue 19) was ~10 % less noisy on these nodes that never sway (113 of 60,000 axes
        // above 0.05), but takes a swaying person's net turn for zero error
        // (tst_synchronizer's swayIsNotTakenForZeroError). Allowed: 0.8 %, plus 3 for the small
        // counts of the sanitizer build's 10 seeds; none may pass twice that, and the RMS stays
        // far below.
        QVERIFY2(std::size_t(1000) * total.axesOver005 <= std::size_t(8) * total.nodes * 3 + 3000,
                 "more than 0.8 % of node axes keep a zero error above 0.05 deg/s");
        QVERIFY(total.worstResidualDegS < 0.1);
        QVERIFY(std::sqrt(total.sumSquaresDegS / static_cast<double>(3 * total.nodes)) < 0.02);
    }

    void droppedSamplesAreBridgedAndFlagged()
    {
        SimulationOptions o = optionsFor(10, 77);
        o.dropProbability = 0.002;
        Simulated s = simulate(o);
        const std::vector<SimulatedNode>& nodes = s.nodes;
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        std::size_t totalDropped = 0;
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const NodeSyncReport& r = out.report.nodes[i];
            QCOMPARE(r.delaySamples, s.startDelay[i]);
            QCOMPARE(r.bridgedSamples, nodes[i].dropped.size());
            totalDropped += nodes[i].dropped.size();
            // The flags sit exactly where samples were lost: slot k of the node is common
            // sample k + delay; the output starts at the common begin.
            for (const std::size_t k : nodes[i].dropped) {
                const auto common =
                    static_cast<std::int64_t>(k) + r.delaySamples - out.report.commonBeginSample;
                if (common >= 0 &&
                    common < static_cast<std::int64_t>(out.nodes[i].bridged.size())) {
                    QCOMPARE(int(out.nodes[i].bridged[static_cast<std::size_t>(common)]), 1);
                }
            }
            const auto flagged = static_cast<std::size_t>(
                std::count(out.nodes[i].bridged.begin(), out.nodes[i].bridged.end(), 1));
            QVERIFY(flagged <= nodes[i].dropped.size());
        }
        QVERIFY(totalDropped > 20); // the test saw drops
        // Every node has the same samples on the same times.
        for (const SynchronizedNode& n : out.nodes) {
            QCOMPARE(n.stream.size(), out.nodes.front().stream.size());
            QCOMPARE(n.stream.time.front(), TimeNs(0));
            QCOMPARE(n.stream.time[1] - n.stream.time[0], TimeNs(20'000'000));
        }
    }

    void clockDriftIsMeasuredAndResampled()
    {
        // 1500 ppm over ADL 4's 2.6 min drifts as far (12 samples) as 50 ppm over 80 minutes.
        constexpr double kPpm = 1500.0;
        Simulated s = simulate(optionsFor(4, 5), [](std::vector<SimulatedNode>& nodes) {
            nodes[2].clock.ppm = kPpm; // left lower arm
        });
        const SimulatedNode fast = s.nodes[2];
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        const NodeSyncReport& r = out.report.nodes[2];
        QCOMPARE(r.delaySamples, s.startDelay[2]);
        QVERIFY(r.clockPpm.has_value());
        qInfo("true %.0f ppm, measured %.0f ppm", kPpm, *r.clockPpm);
        QVERIFY(std::abs(*r.clockPpm - kPpm) < 0.1 * kPpm);
        QVERIFY(r.resampled);
        // After resampling, the node's last motion start lines up with the waist's again.
        const auto& waist = out.nodes[5].stream;
        const auto& arm = out.nodes[2].stream;
        const std::vector<MotionOnset> we = MotionOnsetDetector().findAll(waist, 100);
        const std::vector<MotionOnset> ae = MotionOnsetDetector().findAll(arm, 100);
        QVERIFY(we.size() >= 4 && ae.size() == we.size());
        const auto lastLag =
            static_cast<long long>(ae.back().sample) - static_cast<long long>(we.back().sample);
        const auto firstLag =
            static_cast<long long>(ae.front().sample) - static_cast<long long>(we.front().sample);
        QVERIFY2(std::llabs(lastLag - firstLag) <= 2,
                 qPrintable(QString::number(lastLag - firstLag)));
        // Other nodes keep their clocks.
        for (std::size_t i = 0; i < out.report.nodes.size(); ++i) {
            if (i != 2) {
                QVERIFY(!out.report.nodes[i].resampled);
            }
        }
    }

    void withoutTimestampsCorrelationAligns_data()
    {
        QTest::addColumn<int>("refine");
        QTest::newRow("median of the matched starts") << 0;
        QTest::newRow("refined by correlation, +-3 samples") << 3;
    }
    void withoutTimestampsCorrelationAligns()
    {
        QFETCH(int, refine);
        SyncParams params;
        params.correlationRefineSamples = refine;
        std::size_t nodes = 0;
        std::size_t within1 = 0;
        std::size_t exact = 0;
        for (int adl = 1; adl <= 10; ++adl) {
            for (std::uint64_t seed = 1; seed <= 3; ++seed) {
                Simulated s =
                    simulate(optionsFor(adl, 31 * seed + static_cast<std::uint64_t>(adl)));
                for (SyncInput& in : s.inputs) {
                    in.firstCounter.reset(); // as from a Consensys export
                }
                SynchronizedSession out;
                try {
                    out = SessionSynchronizer(params).run(std::move(s.inputs));
                } catch (const SyncError& e) {
                    QFAIL(
                        qPrintable(QString("ADL %1 seed %2: %3").arg(adl).arg(seed).arg(e.what())));
                }
                for (std::size_t i = 0; i < s.nodes.size(); ++i) {
                    const NodeSyncReport& r = out.report.nodes[i];
                    QVERIFY(r.method == (i == 5 ? SyncMethod::Reference : SyncMethod::Correlation));
                    const auto off = std::llabs(r.delaySamples - s.startDelay[i]);
                    ++nodes;
                    within1 += off <= 1 ? 1 : 0;
                    exact += off == 0 ? 1 : 0;
                    QVERIFY2(off <= 10,
                             qPrintable(
                                 QString("ADL %1 node %2 off by %3").arg(adl).arg(r.id).arg(off)));
                }
            }
        }
        qInfo("without time stamps, refinement %d: %zu of %zu delays exact, %zu within 1 sample",
              refine, exact, nodes, within1);
        QVERIFY(2 * within1 >= nodes);
    }

    void aLateFirstStartDoesNotPickTheWrongWrap()
    {
        // The thesis's wrap choice trusts the first motion starts. Here the right thigh's first
        // start comes 1.4 s after the waist's (more than half the 2 s wrap), but every later
        // start agrees: the majority decides, and the report says what happened.
        Simulated s = simulate(optionsFor(2, 11));
        CalibratedStream& thigh = s.inputs[0].stream;
        const auto onset = MotionOnsetDetector().find(thigh);
        QVERIFY(onset.has_value());
        // Hold the thigh still for the first 1.4 s of its first movement.
        const Eigen::Vector3d rest = thigh.gyr[onset->sample - 30];
        for (std::size_t k = onset->sample - 5; k < onset->sample + 70; ++k) {
            thigh.gyr[k] = rest;
        }
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        const NodeSyncReport& r = out.report.nodes[0];
        QCOMPARE(r.delaySamples, s.startDelay[0]);
        const bool warned = std::any_of(r.warnings.begin(), r.warnings.end(), [](const auto& w) {
            return w.find("more than half the 2 s counter wrap") != std::string::npos;
        });
        QVERIFY(warned);
    }

    void aJumpOfDaysIsRefusedBeforeItIsBridged()
    {
        // Issue 22: a Consensys file whose time stamps jumped 3 days took 974 MB of bridged
        // samples; 9.5 years was std::bad_alloc. Half an hour is still a gap to bridge.
        for (const double hours : {72.0, 0.5}) {
            Simulated s = simulate(optionsFor(2, 11));
            CalibratedStream& thigh = s.inputs[0].stream;
            for (std::size_t k = 400; k < thigh.size(); ++k) {
                thigh.time[k] += static_cast<TimeNs>(hours * 3.6e12);
            }
            try {
                const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
                QCOMPARE(hours, 0.5);
                QCOMPARE(out.report.nodes[0].gaps.size(), std::size_t(1));
                QVERIFY(out.report.nodes[0].bridgedSamples >= 89'999);
            } catch (const SyncError& e) {
                QCOMPARE(hours, 72.0);
                QCOMPARE(e.file(), std::filesystem::path("nodes/node1.csv"));
                QCOMPARE(e.position(), std::int64_t(400));
                QVERIFY2(QString::fromStdString(e.sentence()).contains("jump 72.0 hours"),
                         e.what());
            }
        }
    }

    void tenSecondsTheReferenceLostAreBlamedOnIt()
    {
        // Issue 22: 10 s lost from the waist (the reference) are five whole counter wraps, so
        // its time stamps cannot show them. Every other node then looked 10 s off, and each
        // was warned about; the one warning belongs to the waist.
        Simulated s = simulate(optionsFor(10, 3));
        const auto waist = static_cast<std::size_t>(
            std::find_if(s.inputs.begin(), s.inputs.end(),
                         [](const SyncInput& in) { return in.location == BodyLocation::Waist; }) -
            s.inputs.begin());
        QVERIFY(waist < s.inputs.size());
        CalibratedStream& w = s.inputs[waist].stream;
        // Lost after its first motion start, as the demo session's node 6 did.
        const auto onset = MotionOnsetDetector().find(w);
        QVERIFY(onset.has_value());
        const std::size_t kFrom = onset->sample + 1000;
        constexpr std::size_t kLost = 500;
        QVERIFY(w.size() > kFrom + 2 * kLost);
        const TimeNs shift = w.time[kFrom + kLost] - w.time[kFrom];
        for (std::size_t k = kFrom + kLost; k < w.size(); ++k) {
            w.time[k] -= shift;
        }
        auto cut = [&](auto& v) {
            v.erase(v.begin() + static_cast<std::ptrdiff_t>(kFrom),
                    v.begin() + static_cast<std::ptrdiff_t>(kFrom + kLost));
        };
        cut(w.time);
        cut(w.acc);
        cut(w.gyr);
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        auto says = [](const NodeSyncReport& r, const char* text) {
            return std::any_of(r.warnings.begin(), r.warnings.end(), [&](const std::string& w) {
                return w.find(text) != std::string::npos;
            });
        };
        QString all;
        for (const std::string& line : out.report.warningLines()) {
            all += QString::fromStdString(line) + "\n";
        }
        QVERIFY2(says(out.report.nodes[waist], "this node most likely lost about 10."),
                 qPrintable(all));
        for (std::size_t i = 0; i < out.report.nodes.size(); ++i) {
            if (i != waist) {
                QVERIFY2(!says(out.report.nodes[i], "more than half the 2 s counter wrap"),
                         qPrintable(QString("node %1 is blamed").arg(out.report.nodes[i].id)));
            }
        }
    }

    void aFirstStartTheWaistLacksDoesNotPickTheWrongWrap()
    {
        // CMU 115_06 (picking up a box): moving from standing into the clip's first pose turns
        // the arms and legs but hardly the pelvis, so every node but the waist and back has a
        // first start 4.5 s before the waist's, near two whole wraps. Pairing the first starts
        // explains as many of the waist's starts as the true alignment does, but 0.45 s apart
        // instead of together; the closer alignment wins.
        SimulationOptions o;
        if (qEnvironmentVariableIsEmpty("INERTIALAB_CMU_DIR")) {
            QSKIP("INERTIALAB_CMU_DIR is not set (ctest sets it)");
        }
        o.bvh = qEnvironmentVariable("INERTIALAB_CMU_DIR").toStdString() + "/115_06.bvh";
        o.seed = 1;
        Simulated s = simulate(o);
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        for (std::size_t i = 0; i < out.report.nodes.size(); ++i) {
            QCOMPARE(out.report.nodes[i].delaySamples, s.startDelay[i]);
        }
    }

    void aNodeThatNeverMovesIsNamed()
    {
        Simulated s = simulate(optionsFor(6, 3));
        s.inputs[3].stream = stillStream(s.inputs[3].stream.size());
        try {
            SessionSynchronizer().run(std::move(s.inputs));
            QFAIL("a still node was synchronized");
        } catch (const SyncError& e) {
            QCOMPARE(e.file(), std::filesystem::path("nodes/node4.csv"));
            QVERIFY(e.sentence().find("never moves") != std::string::npos);
        }
    }

    void swayingSubjectsKeepTheirZeroErrorWithinATenth()
    {
        // People who stand "still" sway (PosturalSway: the trunk turns at ~1 deg/s). Over the
        // protocol's quiet lead-in the zero error is still found within 0.1 deg/s, and every
        // delay is exact.
        double worst = 0.0;
        double sumSquares = 0.0;
        std::size_t axes = 0;
        std::size_t exact = 0;
        std::size_t nodes = 0;
        double trunkRms = 0.0;
        double worstPlain = 0.0; // the thesis's plain mean over the same window
        for (const int adl : {2, 5, 6, 8}) {
            for (std::uint64_t seed = 1; seed <= (kSeeds >= 200 ? 10 : 2); ++seed) {
                SimulationOptions o = optionsFor(adl, 500 + seed);
                o.sway = true;
                Simulated s = simulate(o);
                // The back node's true rate over its first 3 s (standing still, swaying).
                const SimulatedNode& back = s.nodes[8];
                QCOMPARE(back.location, BodyLocation::Back);
                double sq = 0.0;
                for (std::size_t k = 0; k < 150; ++k) {
                    sq += back.ideal[k].angularRate.squaredNorm();
                }
                trunkRms = std::max(trunkRms, std::sqrt(sq / 150.0) * kDegPerRad);
                const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
                for (std::size_t i = 0; i < s.nodes.size(); ++i) {
                    const NodeSyncReport& r = out.report.nodes[i];
                    ++nodes;
                    exact += r.delaySamples == s.startDelay[i] ? 1 : 0;
                    const Eigen::Vector3d residual =
                        (r.zeroError.offset - s.restBiasRadS[i]) * kDegPerRad;
                    worst = std::max(worst, residual.cwiseAbs().maxCoeff());
                    worstPlain =
                        std::max(worstPlain, ((r.zeroError.before - s.restBiasRadS[i]) * kDegPerRad)
                                                 .cwiseAbs()
                                                 .maxCoeff());
                    sumSquares += residual.squaredNorm();
                    axes += 3;
                }
            }
        }
        qInfo("swaying subjects, %zu nodes: delays exact %zu; zero error RMS %.4f deg/s, worst "
              "%.4f (a plain mean: %.4f); the back node's sway reads up to %.2f deg/s RMS",
              nodes, exact, std::sqrt(sumSquares / static_cast<double>(axes)), worst, worstPlain,
              trunkRms);
        QCOMPARE(exact, nodes);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
        QVERIFY(trunkRms > 0.5 && trunkRms < 2.5); // of the order of 1 deg/s, as in people
    }

    void peopleWithStaggeredOnsetsAlignWithinASample()
    {
        // Subjects who move like people: they sway, and their segments set off up to 0.5 s
        // apart (ProceduralMotion::setOnsetStagger). Free-running nodes are aligned by their
        // counters within one sample; the motion starts, which now disagree by up to half a
        // second, only cross-check them and refuse nothing.
        std::size_t nodes = 0;
        std::size_t within1 = 0;
        double spreadSum = 0.0;
        double spreadMax = 0.0;
        std::size_t sessions = 0;
        QStringList failures;
        // The same 48 sessions in every build: the spread asserted below is a property of
        // these seeds, and two seeds per ADL (12 sessions) are too few to show it.
        for (const int adl : {2, 4, 5, 6, 8, 9}) {
            for (std::uint64_t seed = 1; seed <= 8; ++seed) {
                SimulationOptions o = optionsFor(adl, 900 + seed);
                o.makeRealistic();
                Simulated s = simulate(o);
                // How far apart the segments really set off, s.
                std::int64_t first = INT64_MAX;
                std::int64_t last = INT64_MIN;
                for (std::size_t i = 0; i < s.nodes.size(); ++i) {
                    const std::int64_t at =
                        s.startDelay[i] + SessionSimulator::motionStartSample(s.nodes[i]);
                    first = std::min(first, at);
                    last = std::max(last, at);
                }
                spreadSum += static_cast<double>(last - first) / 50.0;
                spreadMax = std::max(spreadMax, static_cast<double>(last - first) / 50.0);
                ++sessions;
                SynchronizedSession out;
                try {
                    out = SessionSynchronizer().run(std::move(s.inputs));
                } catch (const Error& e) {
                    failures << QString("ADL %1 seed %2: %3").arg(adl).arg(seed).arg(e.what());
                    nodes += s.nodes.size();
                    continue;
                }
                for (std::size_t i = 0; i < s.nodes.size(); ++i) {
                    ++nodes;
                    const std::int64_t off = out.report.nodes[i].delaySamples - s.startDelay[i];
                    within1 += std::llabs(off) <= 1 ? 1 : 0;
                }
            }
        }
        qInfo("people with staggered onsets: %zu of %zu nodes within one sample; the nodes' "
              "motion starts %.2f s apart on average, at most %.2f %s",
              within1, nodes, spreadSum / static_cast<double>(sessions), spreadMax,
              qPrintable(failures.join("; ")));
        QVERIFY(failures.isEmpty());
        QCOMPARE(within1, nodes);
        // A node starts with the first of the segments it hangs from (a thigh turns with the
        // pelvis), so the nodes' spread is less than the segments' delays.
        QVERIFY(spreadSum / static_cast<double>(sessions) > 0.08);
        QVERIFY(spreadMax > 0.25);
    }

    void shortTrialsOnOneClockAlignExactly()
    {
        // Laboratory trials written as Consensys exports (physical units, one shared clock):
        // 15-20 s, a second of swaying before moving. Read back from disk, every node is where
        // its time stamps put it, within one sample of the truth.
        QTemporaryDir dir;
        std::size_t nodes = 0;
        std::size_t within1 = 0;
        double worst = 0.0; // zero error against the truth, deg/s
        double sumSquares = 0.0;
        std::size_t axes = 0;
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            for (const TrialEvent event :
                 {TrialEvent::NearFall, TrialEvent::Fall, TrialEvent::None}) {
                SimulationOptions o;
                o.seed = seed;
                o.makeRealistic();
                o.trial = TrialPlan{event, std::nullopt, event == TrialEvent::None ? 0 : 5, seed,
                                    std::nullopt};
                o.minStartGapS = 0.0;
                o.maxStartGapS = 0.1;
                o.rateHz = 128.0;
                o.format = SimulationOptions::Format::Consensys;
                const std::filesystem::path folder =
                    dir.filePath(QString("t%1-%2").arg(seed).arg(int(event))).toStdString();
                SessionSimulator(o).write(folder);
                const ProcessedSession processed = ProcessedSession::open(folder);
                const SynchronizedSession& out = processed.requireSynced();
                const nlohmann::json truth =
                    nlohmann::json::parse(std::ifstream(folder / "ground_truth" / "truth.json"));
                std::map<int, std::int64_t> delay;
                std::map<int, Eigen::Vector3d> bias;
                for (const nlohmann::json& n : truth["nodes"]) {
                    delay[n["id"].get<int>()] = n["start_delay_samples"].get<std::int64_t>();
                    const auto b = n["gyro_bias_rad_s"].get<std::vector<double>>();
                    bias[n["id"].get<int>()] = Eigen::Vector3d(b[0], b[1], b[2]);
                }
                for (const NodeSyncReport& r : out.report.nodes) {
                    const Eigen::Vector3d e = (r.zeroError.offset - bias[r.id]) * kDegPerRad;
                    worst = std::max(worst, e.cwiseAbs().maxCoeff());
                    sumSquares += e.squaredNorm();
                    axes += 3;
                }
                const std::int64_t refDelay = delay[out.report.nodes.front().id];
                const std::int64_t refGot = out.report.nodes.front().delaySamples;
                for (const NodeSyncReport& r : out.report.nodes) {
                    ++nodes;
                    QCOMPARE(r.method == SyncMethod::SharedClock ||
                                 r.method == SyncMethod::Reference,
                             true);
                    const std::int64_t off = (r.delaySamples - refGot) - (delay[r.id] - refDelay);
                    within1 += std::llabs(off) <= 1 ? 1 : 0;
                }
            }
        }
        qInfo("short trials on one clock: %zu of %zu nodes within one sample; zero error RMS "
              "%.4f deg/s, worst %.4f",
              within1, nodes, std::sqrt(sumSquares / static_cast<double>(axes)), worst);
        QCOMPARE(within1, nodes);
        QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
    }

    void aSharedClockAlignsExactly()
    {
        // Consensys-style nodes: no counters, every first sample stamped by one clock (Unix
        // time, ms with a few ms of jitter). The time stamps decide, exactly; the motion
        // starts only check them, and a node whose clock is off by 1.5 s is kept where its
        // clock puts it, with a warning.
        std::size_t nodes = 0;
        std::size_t exact = 0;
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            for (const int adl : {3, 6, 9}) {
                Simulated s = simulate(optionsFor(adl, 100 + seed));
                std::mt19937 rng(static_cast<unsigned>(seed));
                std::uniform_int_distribution<int> jitterMs(-3, 3);
                for (std::size_t i = 0; i < s.inputs.size(); ++i) {
                    s.inputs[i].firstCounter.reset();
                    s.inputs[i].clockStartNs = 1'600'000'000'000'000'000LL +
                                               s.startDelay[i] * 20'000'000LL +
                                               jitterMs(rng) * 1'000'000LL;
                }
                const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
                for (std::size_t i = 0; i < out.report.nodes.size(); ++i) {
                    const NodeSyncReport& r = out.report.nodes[i];
                    ++nodes;
                    exact += r.delaySamples == s.startDelay[i] ? 1 : 0;
                    if (r.method != SyncMethod::Reference) {
                        QCOMPARE(r.method, SyncMethod::SharedClock);
                        QCOMPARE(r.confidence, 1.0);
                    }
                    for (const std::string& w : r.warnings) {
                        QVERIFY2(w.find("shared clock") == std::string::npos, w.c_str());
                    }
                }
            }
        }
        QCOMPARE(exact, nodes);

        Simulated s = simulate(optionsFor(6, 3));
        for (std::size_t i = 0; i < s.inputs.size(); ++i) {
            s.inputs[i].firstCounter.reset();
            s.inputs[i].clockStartNs =
                s.startDelay[i] * 20'000'000LL + (i == 2 ? 1'500'000'000 : 0);
        }
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        QCOMPARE(out.report.nodes[2].delaySamples - out.report.nodes[5].delaySamples,
                 s.startDelay[2] - s.startDelay[5] + 75);
        const auto& w = out.report.nodes[2].warnings;
        std::string all;
        for (const std::string& x : w) {
            all += x + " | ";
        }
        QVERIFY2(std::any_of(w.begin(), w.end(),
                             [](const std::string& x) {
                                 return x.find("by the shared clock its motion starts come") !=
                                            std::string::npos &&
                                        x.find(" after the reference's") != std::string::npos;
                             }),
                 all.c_str());
    }

    void aSessionInWhichNobodyMovesIsValid()
    {
        // Quiet standing: no node moves. Nothing can be aligned by motion, and nothing needs
        // to be: the session is synchronized by the counters, with a warning, not refused.
        Simulated s = simulate(optionsFor(6, 3));
        for (SyncInput& in : s.inputs) {
            in.stream = stillStream(1500);
        }
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        QCOMPARE(out.nodes.size(), std::size_t(10));
        for (const NodeSyncReport& r : out.report.nodes) {
            QVERIFY(!r.moves);
            QVERIFY(r.zeroError.measured);
            if (r.method != SyncMethod::Reference) {
                QCOMPARE(r.method, SyncMethod::Unverified);
                QVERIFY(std::any_of(r.warnings.begin(), r.warnings.end(), [](const auto& w) {
                    return w.find("no node moves") != std::string::npos;
                }));
            }
        }
        QVERIFY(out.report.commonEndSample > out.report.commonBeginSample);
    }

    void aFileFromAnotherRecordingIsNamed()
    {
        Simulated s = simulate(optionsFor(5, 3));
        Simulated other = simulate(optionsFor(4, 9));
        s.inputs[7] = std::move(other.inputs[7]);
        s.inputs[7].file = "nodes/node8.csv";
        try {
            SessionSynchronizer().run(std::move(s.inputs));
            QFAIL("a foreign recording was synchronized");
        } catch (const SyncError& e) {
            QCOMPARE(e.file(), std::filesystem::path("nodes/node8.csv"));
            QVERIFY(e.sentence().find("another session") != std::string::npos);
        }
    }

    void aNodeAtAnotherRateIsResampledAndSaysSo()
    {
        Simulated s = simulate(optionsFor(6, 8));
        // Node 2 at 100 Hz (each sample twice, midway stamps interpolated), no counter: it is
        // brought to the session's 50 Hz and aligned as before.
        const CalibratedStream original = s.inputs[1].stream;
        CalibratedStream fast;
        for (std::size_t k = 0; k + 1 < original.size(); ++k) {
            fast.time.push_back(original.time[k]);
            fast.acc.push_back(original.acc[k]);
            fast.gyr.push_back(original.gyr[k]);
            fast.time.push_back((original.time[k] + original.time[k + 1]) / 2);
            fast.acc.push_back((original.acc[k] + original.acc[k + 1]) / 2);
            fast.gyr.push_back((original.gyr[k] + original.gyr[k + 1]) / 2);
        }
        s.inputs[1].stream = fast;
        s.inputs[1].firstCounter.reset();
        const std::int64_t delay = s.startDelay[1];
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        const auto& warnings = out.report.nodes[1].warnings;
        QVERIFY2(std::any_of(warnings.begin(), warnings.end(),
                             [](const std::string& w) {
                                 return w.find("recorded at 100") != std::string::npos &&
                                        w.find("resampled to the session's 50 Hz (low-passed") !=
                                            std::string::npos;
                             }),
                 warnings.empty() ? "no warning" : warnings.front().c_str());
        QVERIFY(std::abs(out.report.nodes[1].delaySamples - delay) <= 1);
    }

    void slotGridBridgesGapsAndDropsRepeats()
    {
        // Samples at slots 0, 1, 2, 5, 5 (a repeated stamp), 6: slots 3 and 4 were lost.
        CalibratedStream s;
        for (const int slot : {0, 1, 2, 5, 5, 6}) {
            s.time.push_back(static_cast<TimeNs>(slot) * 20'000'000 + 3'000); // stamp jitter
            s.acc.emplace_back(slot, 0, 0);
            s.gyr.emplace_back(0, slot, 0);
        }
        const SlotGrid copy = SlotGrid::place(s, 50.0);
        const SlotGrid moved = SlotGrid::place(CalibratedStream(s), 50.0);
        for (const SlotGrid* g : {&copy, &moved}) {
            QCOMPARE(g->stream.size(), std::size_t(7));
            QCOMPARE(g->bridgedSamples, std::size_t(2));
            QCOMPARE(g->repeatedSamples, std::size_t(1));
            QCOMPARE(g->gaps.size(), std::size_t(1));
            QCOMPARE(g->gaps[0].afterSample, std::size_t(2));
            QCOMPARE(g->gaps[0].missingSamples, std::int64_t(2));
            const std::vector<std::uint8_t> flags = {0, 0, 0, 1, 1, 0, 0};
            QVERIFY(g->bridged == flags);
            // Interpolated between slot 2 and slot 5: 3 and 4.
            QVERIFY(std::abs(g->stream.acc[3].x() - 3.0) < 1e-12);
            QVERIFY(std::abs(g->stream.gyr[4].y() - 4.0) < 1e-12);
            QCOMPARE(g->stream.time[6], TimeNs(120'000'000));
        }
        // Without gaps the moved stream keeps its memory.
        CalibratedStream clean;
        for (int k = 0; k < 5; ++k) {
            clean.time.push_back(static_cast<TimeNs>(k) * 20'000'000);
            clean.acc.emplace_back(0, 0, 9.81);
            clean.gyr.emplace_back(0, 0, 0);
        }
        const Eigen::Vector3d* data = clean.gyr.data();
        const SlotGrid g = SlotGrid::place(std::move(clean), 50.0);
        QCOMPARE(g.stream.gyr.data(), data);
        QCOMPARE(g.bridgedSamples, std::size_t(0));
    }

    void reportJsonHasTheDocumentedKeys()
    {
        Simulated s = simulate(optionsFor(7, 12));
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        const nlohmann::json j = out.report.toJson();
        for (const char* key : {"schema", "reference_id", "rate_hz", "common_begin_sample",
                                "common_end_sample", "nodes"}) {
            QVERIFY2(j.contains(key), key);
        }
        for (const nlohmann::json& n : j["nodes"]) {
            for (const char* key :
                 {"id", "location", "file", "method", "delay_samples", "delay_ms",
                  "motion_start_sample", "confidence", "events_matched", "events_compared", "gaps",
                  "bridged_samples", "clock_ppm", "resampled", "zero_error", "warnings"}) {
                QVERIFY2(n.contains(key), key);
            }
            QCOMPARE(n["delay_ms"].get<double>(), n["delay_samples"].get<double>() * 20.0);
        }
        QCOMPARE(j["reference_id"].get<int>(), 6); // the waist
    }

    void anotherReferenceGivesTheSameDelays()
    {
        Simulated s = simulate(optionsFor(9, 21));
        SyncParams params;
        params.reference = BodyLocation::Back;
        const SynchronizedSession out = SessionSynchronizer(params).run(std::move(s.inputs));
        QCOMPARE(out.report.referenceId, 9);
        for (std::size_t i = 0; i < s.nodes.size(); ++i) {
            QCOMPARE(out.report.nodes[i].delaySamples, s.startDelay[i]);
        }
    }

    void brokenTimeStampsAreNamed()
    {
        Simulated s = simulate(optionsFor(6, 14));
        s.inputs[4].stream.time[300] = s.inputs[4].stream.time[299] - 1'000'000; // backwards
        try {
            SessionSynchronizer().run(std::move(s.inputs));
            QFAIL("time going backwards was accepted");
        } catch (const SyncError& e) {
            QCOMPARE(e.file(), std::filesystem::path("nodes/node5.csv"));
            QCOMPARE(e.position(), std::int64_t(300));
            QVERIFY(e.where() == Error::Where::Sample);
        }
        Simulated t = simulate(optionsFor(6, 14));
        std::fill(t.inputs[2].stream.time.begin(), t.inputs[2].stream.time.end(), TimeNs(0));
        try {
            SessionSynchronizer().run(std::move(t.inputs));
            QFAIL("constant time stamps were accepted");
        } catch (const SyncError& e) {
            QCOMPARE(e.file(), std::filesystem::path("nodes/node3.csv"));
            QVERIFY(e.sentence().find("do not advance") != std::string::npos);
        }
    }

    void aMissingReferenceLocationIsReported()
    {
        Simulated s = simulate(optionsFor(5, 15));
        s.inputs.erase(s.inputs.begin() + 5); // no waist node
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        QCOMPARE(out.report.referenceId, 1);
        QVERIFY(!out.report.nodes[0].warnings.empty());
        QVERIFY(out.report.nodes[0].warnings[0].find("no waist node") != std::string::npos);
    }

    void withoutTimestampsConfidenceIsNotZero()
    {
        // Neighbouring delays match the same starts; they are not rival alignments.
        Simulated s = simulate(optionsFor(10, 16));
        for (SyncInput& in : s.inputs) {
            in.firstCounter.reset();
        }
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        double sum = 0;
        for (const NodeSyncReport& r : out.report.nodes) {
            sum += r.confidence;
        }
        QVERIFY2(sum / 10.0 > 0.3, qPrintable(QString::number(sum / 10.0)));
    }

    void reportRoundTripsThroughItsFile()
    {
        Simulated s = simulate(optionsFor(3, 4));
        const SynchronizedSession out = SessionSynchronizer().run(std::move(s.inputs));
        QTemporaryDir dir;
        const auto file = SyncReport::pathIn(dir.path().toStdString());
        out.report.save(file);
        const SyncReport back = SyncReport::load(file);
        QCOMPARE(back.toJson().dump(), out.report.toJson().dump());
        QCOMPARE(back.nodes.size(), std::size_t(10));
        // A damaged report is an error naming the file.
        std::ofstream(file) << R"({"schema": 1, "nodes": [)";
        try {
            SyncReport::load(file);
            QFAIL("a truncated report loaded");
        } catch (const Error& e) {
            QCOMPARE(e.file(), file);
        }
    }
};

QTEST_APPLESS_MAIN(TstSessionSync)
#include "tst_session_sync.moc"
