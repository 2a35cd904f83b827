// Orientation estimators on simulated sessions, end to end as the workbench runs them
// (calibration files, synchronization, zero-error compensation), against the simulator's truth.
#include "core/Error.h"
#include "core/analysis/SessionOrientationEvaluation.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/simulate/GroundTruth.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <map>
#include <sstream>

using namespace inertialab;

namespace {

std::filesystem::path path(const QTemporaryDir& dir, const QString& name = {})
{
    return (name.isEmpty() ? dir.path() : dir.filePath(name)).toStdString();
}

double meanOf(const std::vector<NodeOrientationScore>& scores)
{
    double sum = 0;
    for (const NodeOrientationScore& s : scores) {
        sum += s.inclinationRmseDeg;
    }
    return sum / static_cast<double>(scores.size());
}

double worstOf(const std::vector<NodeOrientationScore>& scores)
{
    double worst = 0;
    for (const NodeOrientationScore& s : scores) {
        worst = std::max(worst, s.inclinationRmseDeg);
    }
    return worst;
}

/// Seeds for the ADL sweep; fewer under the address sanitizer, which is ten times slower.
std::vector<std::uint64_t> seeds()
{
#if defined(__SANITIZE_ADDRESS__)
    return {21};
#else
    return {21, 22, 23};
#endif
}

} // namespace

class TstSessionOrientation : public QObject {
    Q_OBJECT
private slots:
    void everyAdlStaysWithinBounds_data()
    {
        QTest::addColumn<int>("adl");
        for (int adl = 1; adl <= 10; ++adl) {
            QTest::newRow(qPrintable(QString("ADL %1").arg(adl))) << adl;
        }
    }
    void everyAdlStaysWithinBounds()
    {
        // Per ADL and seed: each estimator's inclination RMSE, the mean over the ten nodes and
        // the worst node. Issue 5: filter and smoother below 1.5 deg on every ADL. The
        // accelerometer's axis misalignment (+-0.5 deg per angle, not removed by the six-pose
        // calibration) puts a floor of about 1 deg under some nodes for every estimator.
        QFETCH(int, adl);
        for (const std::uint64_t seed : seeds()) {
            QTemporaryDir dir;
            SimulationOptions o;
            o.adl = adl;
            o.seed = seed;
            SessionSimulator(o).write(path(dir));
            const auto data = SessionOrientationEvaluation::prepare(path(dir));
            QCOMPARE(data.nodes.size(), std::size_t(10));
            std::map<std::string, std::vector<NodeOrientationScore>> scores;
            QString line;
            for (const std::string& id : EstimatorRegistry::ids()) {
                scores[id] = SessionOrientationEvaluation::score(data, id);
                line += QString(" %1 %2/%3")
                            .arg(QString::fromStdString(id))
                            .arg(meanOf(scores[id]), 0, 'f', 2)
                            .arg(worstOf(scores[id]), 0, 'f', 2);
            }
            qInfo("ADL %d seed %llu, inclination RMSE mean/worst node deg:%s", adl,
                  static_cast<unsigned long long>(seed), qPrintable(line));
            for (const NodeOrientationScore& s : scores["smoother"]) {
                QVERIFY(s.samples > 1000);
            }
            QVERIFY2(meanOf(scores["filter"]) < 1.5, qPrintable(line));
            QVERIFY2(meanOf(scores["smoother"]) < 1.5, qPrintable(line));
            QVERIFY2(worstOf(scores["smoother"]) < 2.0, qPrintable(line));
            // The smoother uses the future: it beats the causal filter on every session.
            QVERIFY2(meanOf(scores["smoother"]) < meanOf(scores["filter"]), qPrintable(line));
        }
    }

    void aMotionCaptureClipToo()
    {
        // CMU "get up from chair" drives the body: the same bounds hold.
        QTemporaryDir dir;
        SimulationOptions o;
        o.bvh = qEnvironmentVariable("INERTIALAB_CMU_DIR").toStdString() + "/111_10.bvh";
        o.seed = 4;
        SessionSimulator(o).write(path(dir));
        const auto data = SessionOrientationEvaluation::prepare(path(dir));
        const double filter = meanOf(SessionOrientationEvaluation::score(data, "filter"));
        const double smoother = meanOf(SessionOrientationEvaluation::score(data, "smoother"));
        qInfo("CMU 111_10: filter %.3f, smoother %.3f deg mean inclination RMSE", filter, smoother);
        QVERIFY(filter < 1.5);
        QVERIFY(smoother < filter);
    }

    void perfectNodesLeaveOnlyTheEstimatorsError()
    {
        // Noiseless nodes (no noise, bias or misalignment; only the ADC's rounding): gyro-only
        // integration then follows the truth closely, which also checks that every sample is
        // compared with the truth at its own time (half a sample off would be a degree).
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 4;
        o.seed = 5;
        o.noiseless = true;
        SessionSimulator(o).write(path(dir));
        const auto data = SessionOrientationEvaluation::prepare(path(dir));
        const auto exact = SessionOrientationEvaluation::score(data, "exact");
        qInfo("noiseless walking, exact: %.3f deg mean, %.3f worst node", meanOf(exact),
              worstOf(exact));
        QVERIFY(meanOf(exact) < 0.25); // 0.14 measured
        QVERIFY(worstOf(exact) < 0.35);
    }

    void clocksThatRunOffAreRefused()
    {
        // Scoring maps samples to truth frames by time; with a crystal error it would drift.
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 2;
        o.clockPpmSigma = 500.0;
        SessionSimulator(o).write(path(dir));
        try {
            SessionOrientationEvaluation::prepare(path(dir));
            QFAIL("a session with drifting clocks was scored");
        } catch (const FormatError& e) {
            QVERIFY2(e.sentence().find("exact clocks") != std::string::npos, e.what());
        }
    }

    void truthIsTheSimulatorsOwn()
    {
        // The reader gives back what the simulator planned: mounts and the segment a node is on.
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 6;
        o.seed = 2;
        const SessionSimulator sim(o);
        const std::vector<SimulatedNode> planned = sim.plan();
        sim.write(path(dir));
        const GroundTruth truth = GroundTruth::load(path(dir));
        QCOMPARE(truth.nodes().size(), planned.size());
        for (const SimulatedNode& p : planned) {
            const GroundTruthNode* n = truth.node(p.id);
            QVERIFY(n != nullptr);
            QVERIFY(n->location == p.location);
            QVERIFY(n->segment == p.mount.segment);
            QVERIFY(n->mountRotation.isApprox(p.mount.rotation, 1e-9) ||
                    n->mountRotation.coeffs().isApprox(-p.mount.rotation.coeffs(), 1e-9));
        }
        QVERIFY(truth.frames() > std::size_t{1000});
        QVERIFY(std::abs(truth.segment(Segment::Pelvis, 0).norm() - 1.0) < 1e-12);
        QVERIFY(truth.node(99) == nullptr);
    }

    void truthWrittenBeforeTheHandsIsRead()
    {
        // Thirteen segments, as the simulator wrote them before the hands: the hands are read
        // as their forearms. The full file's hands are their own (the wrists flex reaching).
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 6;
        o.repetitions = 1;
        SessionSimulator(o).write(path(dir));
        const GroundTruth full = GroundTruth::load(path(dir));
        double wrist = 0;
        for (std::size_t f = 0; f < full.frames(); ++f) {
            wrist = std::max(wrist, full.segment(Segment::RightHand, f)
                                        .angularDistance(full.segment(Segment::RightLowerArm, f)));
        }
        QVERIFY2(wrist > 0.2, qPrintable(QString::number(wrist))); // rad: 15 deg of extension
        const std::filesystem::path csv = path(dir, "ground_truth/segments.csv");
        std::stringstream handless;
        {
            std::ifstream in(csv);
            for (std::string line; std::getline(in, line);) {
                // Drop the last eight columns (the hands' w, x, y, z).
                std::size_t cut = line.size();
                for (int k = 0; k < 8; ++k) {
                    cut = line.rfind(',', cut - 1);
                }
                handless << line.substr(0, cut) << '\n';
            }
        }
        QVERIFY(handless.str().find("left_foot_qz\n") != std::string::npos);
        std::ofstream(csv) << handless.str();
        const GroundTruth old = GroundTruth::load(path(dir));
        QCOMPARE(old.frames(), full.frames());
        for (std::size_t f = 0; f < old.frames(); f += 50) {
            QVERIFY(old.segment(Segment::RightHand, f)
                        .isApprox(old.segment(Segment::RightLowerArm, f), 1e-12));
            QVERIFY(old.segment(Segment::LeftHand, f)
                        .isApprox(old.segment(Segment::LeftLowerArm, f), 1e-12));
            QVERIFY(old.segment(Segment::LeftFoot, f)
                        .isApprox(full.segment(Segment::LeftFoot, f), 1e-12));
        }
    }

    void badTruthIsNamed()
    {
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 2;
        SessionSimulator(o).write(path(dir));
        const std::filesystem::path csv = path(dir, "ground_truth/segments.csv");
        // A cell that is not a number: the error names the file and the line.
        {
            std::ifstream in(csv);
            std::string header;
            std::string first;
            std::getline(in, header);
            std::getline(in, first);
            std::ofstream(csv) << header << '\n' << first << '\n' << "1,20000000,x\n";
        }
        try {
            GroundTruth::load(path(dir));
            QFAIL("a broken segments.csv was read");
        } catch (const FormatError& e) {
            QCOMPARE(e.file(), csv);
            QCOMPARE(e.position(), std::int64_t(3));
            QVERIFY(e.where() == Error::Where::Line);
        }
        // A truth cut short: the frame count disagrees with truth.json.
        {
            std::ifstream in(csv);
            std::string header;
            std::string first;
            std::getline(in, header);
            std::getline(in, first);
            std::ofstream(csv) << header << '\n' << first << '\n';
        }
        try {
            GroundTruth::load(path(dir));
            QFAIL("a truncated segments.csv was read");
        } catch (const FormatError& e) {
            QVERIFY2(e.sentence().find("cut short") != std::string::npos, e.what());
        }
        // No ground truth at all: a sentence saying so, naming the session.
        std::filesystem::remove_all(path(dir, "ground_truth"));
        QVERIFY(!GroundTruth::existsIn(path(dir)));
        try {
            SessionOrientationEvaluation::prepare(path(dir));
            QFAIL("a session without truth was scored");
        } catch (const FormatError& e) {
            QVERIFY(e.sentence().find("ground_truth") != std::string::npos);
        }
    }
};

QTEST_APPLESS_MAIN(TstSessionOrientation)
#include "tst_session_orientation.moc"
