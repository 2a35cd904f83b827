// Rest and motion phases for the timeline, against the simulator's labelled phases.
#include "core/analysis/RestPhases.h"
#include "core/analysis/TruthAlignedSession.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <nlohmann/json.hpp>

using namespace inertialab;

class TstRestPhases : public QObject {
    Q_OBJECT
private slots:
    void shortStillnessStaysMotion()
    {
        // 2 s still, 1 s moving with a 0.4 s pause inside, 2 s still; 50 Hz.
        std::vector<Eigen::Vector3d> g(250, Eigen::Vector3d::Zero());
        for (std::size_t i = 100; i < 150; ++i) {
            g[i] = Eigen::Vector3d(1.0, 0, 0);
        }
        for (std::size_t i = 170; i < 190; ++i) {
            g[i] = Eigen::Vector3d(0, 0.5, 0);
        }
        const auto phases = RestPhases::of({&g}, 50.0);
        QCOMPARE(phases.size(), std::size_t(3));
        QVERIFY(phases[0].rest && phases[0].begin == 0 && phases[0].end == 100);
        QVERIFY(!phases[1].rest && phases[1].begin == 100 && phases[1].end == 190);
        QVERIFY(phases[2].rest && phases[2].end == 250);
        QVERIFY(RestPhases::of({}, 50.0).empty());
    }

    void simulatedRestsAreFound_data()
    {
        QTest::addColumn<int>("adl");
        QTest::newRow("ADL 4 walking") << 4;
        QTest::newRow("ADL 10 sequence") << 10;
    }
    void simulatedRestsAreFound()
    {
        // The simulator labels every phase; its rests (still, rest, holds) are where the body
        // does not move. Away from each phase's edges (0.5 s), the detector agrees.
        QFETCH(int, adl);
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = adl;
        o.seed = 12;
        SessionSimulator(o).write(dir.path().toStdString());
        const TruthAlignedSession a = TruthAlignedSession::open(dir.path().toStdString());
        std::vector<const std::vector<Eigen::Vector3d>*> gyr;
        for (const SynchronizedNode& n : a.synced.nodes) {
            gyr.push_back(&n.stream.gyr);
        }
        const auto phases = RestPhases::of(gyr, a.rateHz());
        std::vector<bool> rest(gyr.front()->size(), false);
        for (const auto& p : phases) {
            for (std::size_t i = p.begin; i < p.end; ++i) {
                rest[i] = p.rest;
            }
        }
        std::ifstream f(dir.filePath("ground_truth/truth.json").toStdString());
        const nlohmann::json truth = nlohmann::json::parse(f);
        std::size_t agree = 0;
        std::size_t compared = 0;
        for (const auto& phase : truth["phases"]) {
            const std::string label = phase["label"];
            const auto endsWith = [&label](const std::string& tail) {
                return label.size() >= tail.size() &&
                       label.compare(label.size() - tail.size(), tail.size(), tail) == 0;
            };
            // "still", "stand still", "lie still", "rest", "hold the reach", "stand on the
            // stool": the body holds a posture.
            const bool still = endsWith("still") || label == "rest" ||
                               label.rfind("hold", 0) == 0 || label.rfind("stand on", 0) == 0;
            const double b = phase["begin_s"].get<double>() + 0.5;
            const double e = phase["end_s"].get<double>() - 0.5;
            for (std::size_t i = 0; i < rest.size(); ++i) {
                const double t = a.timeOf(0, i);
                if (t >= b && t < e) {
                    ++compared;
                    agree += rest[i] == still ? 1 : 0;
                }
            }
        }
        const double share = static_cast<double>(agree) / static_cast<double>(compared);
        qInfo("ADL %d: %zu phases found; %.1f %% of %zu samples agree with the labels", adl,
              phases.size(), 100.0 * share, compared);
        QVERIFY(compared > 1000);
        QVERIFY(share > 0.9);
    }
};

QTEST_APPLESS_MAIN(TstRestPhases)
#include "tst_rest_phases.moc"
