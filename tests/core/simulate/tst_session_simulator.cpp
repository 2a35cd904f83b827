// Simulated sessions as a user of the simulator sees them: files, truth and determinism.
#include "core/analysis/RecordingInspection.h"
#include "core/calibration/StreamCalibrator.h"
#include "core/io/TextFile.h"
#include "core/session/Session.h"
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/BvhMotion.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>
#include <numbers>

using namespace inertialab;
using nlohmann::json;

namespace {

std::filesystem::path path(const QTemporaryDir& d)
{
    return d.path().toStdString();
}

json truthOf(const std::filesystem::path& folder)
{
    return json::parse(TextFile::readAll(folder / "ground_truth" / "truth.json"));
}

} // namespace

class TstSessionSimulator : public QObject {
    Q_OBJECT
private slots:
    void deterministicForSeed()
    {
        QTemporaryDir a;
        QTemporaryDir b;
        QTemporaryDir c;
        SimulationOptions o;
        o.adl = 6;
        o.seed = 99;
        SessionSimulator(o).write(path(a));
        SessionSimulator(o).write(path(b));
        o.seed = 100;
        SessionSimulator(o).write(path(c));
        for (const char* file : {"nodes/node6.csv", "nodes/node9.csv", "ground_truth/truth.json",
                                 "ground_truth/segments.csv", "calibration/node3.json"}) {
            QVERIFY2(TextFile::readAll(path(a) / file) == TextFile::readAll(path(b) / file), file);
        }
        QVERIFY(TextFile::readAll(path(a) / "nodes/node6.csv") !=
                TextFile::readAll(path(c) / "nodes/node6.csv"));
    }

    void opensAsACalibratedSession()
    {
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 10;
        o.seed = 4;
        SessionSimulator(o).write(path(dir));
        const Session s = Session::open(path(dir));
        QCOMPARE(s.nodes().size(), std::size_t(10));
        QVERIFY(s.warnings().empty());
        QCOMPARE(*s.manifest().protocol.adl, 10);
        const json truth = truthOf(path(dir));
        QCOMPARE(truth["nodes"].size(), std::size_t(10));
        for (std::size_t i = 0; i < 10; ++i) {
            const json& t = truth["nodes"][i];
            const SessionNode& n = s.nodes()[i];
            QCOMPARE(t["id"].get<int>(), n.entry.id);
            QVERIFY(!n.calibration.factoryDefaults);
            // The estimated calibration finds the unit's true levels (within noise and the
            // calibration run's own turn-on bias).
            for (std::size_t a = 0; a < 3; ++a) {
                const double zero = t["errors"]["accel_zero_counts"][a].get<double>();
                const double perCount = t["errors"]["accel_g_per_count"][a].get<double>();
                QVERIFY(std::abs(n.calibration.accelMidpoint(static_cast<int>(a)) - zero) < 1.0);
                QVERIFY(std::abs(n.calibration.accelGPerCount(static_cast<int>(a)) / perCount -
                                 1.0) < 0.005);
                QVERIFY(std::abs(n.calibration.gyroZero[a] -
                                 t["errors"]["gyro_zero_counts"][a].get<double>()) < 2.5);
            }
        }
    }

    void truthMatchesWhatTheFilesShow()
    {
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 5;
        o.seed = 17;
        o.dropProbability = 0.002;
        SessionSimulator(o).write(path(dir));
        const Session s = Session::open(path(dir));
        const json truth = truthOf(path(dir));
        const json* reference = nullptr;
        for (const json& t : truth["nodes"]) {
            if (t["start_delay_samples"].get<int>() == 0) {
                reference = &t;
            }
        }
        QVERIFY(reference != nullptr);
        const std::size_t refIndex = static_cast<std::size_t>((*reference)["id"].get<int>() - 1);
        const RawStream& ref = *s.nodes()[refIndex].recording.raw;
        double gyroMeanError = 0.0;
        for (std::size_t i = 0; i < s.nodes().size(); ++i) {
            const json& t = truth["nodes"][i];
            const SessionNode& node = s.nodes()[i];
            const RawStream& raw = *node.recording.raw;
            // Dropped samples show as counter gaps of the same total.
            const RecordingInspection r = RecordingInspection::of(node.recording);
            QCOMPARE(static_cast<std::size_t>(r.missingSamples), t["dropped_samples"].size());
            // The start delay: sample k of this node carries exactly the timestamp of sample
            // k + delay of the first node (they were taken at the same instant).
            const auto delay = t["start_delay_samples"].get<std::size_t>();
            // Raw index of an undropped sample index, given a node's drop list.
            auto rawIndex = [](const json& drops, std::size_t k) {
                std::size_t before = 0;
                for (const json& d : drops) {
                    before += d.get<std::size_t>() < k ? 1 : 0;
                }
                return k - before;
            };
            const json& mine = t["dropped_samples"];
            const json& theirs = (*reference)["dropped_samples"];
            auto dropped = [](const json& drops, std::size_t k) {
                return std::any_of(drops.begin(), drops.end(),
                                   [k](const json& d) { return d.get<std::size_t>() == k; });
            };
            for (std::size_t k = 0; k < 300; ++k) {
                if (dropped(mine, k) || dropped(theirs, k + delay)) {
                    continue;
                }
                const auto diff = static_cast<std::int16_t>(static_cast<std::uint16_t>(
                    raw.counter[rawIndex(mine, k)] - ref.counter[rawIndex(theirs, k + delay)]));
                QVERIFY2(diff == 0, qPrintable(QString("node %1 sample %2: %3 ticks")
                                                   .arg(node.entry.id)
                                                   .arg(k)
                                                   .arg(diff)));
            }
            // gyro_bias_rad_s is what the calibrated gyro reads at rest: mean over the first 4 s.
            const CalibratedStream cal = StreamCalibrator::apply(node.recording, node.calibration);
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (std::size_t k = 0; k < 200; ++k) {
                mean += cal.gyr[k];
            }
            mean /= 200.0;
            for (std::size_t a = 0; a < 3; ++a) {
                gyroMeanError =
                    std::max(gyroMeanError, std::abs(mean[static_cast<Eigen::Index>(a)] -
                                                     t["gyro_bias_rad_s"][a].get<double>()));
            }
        }
        // Noise of the mean: 0.29 deg/s / sqrt(200) = 0.00036 rad/s; the 1 % scale error and
        // misalignment are negligible at rest.
        QVERIFY2(gyroMeanError < 0.0015, qPrintable(QString::number(gyroMeanError)));
    }

    void everyAdlIsPlausible()
    {
        const BodyModel model;
        for (int adl = 1; adl <= 10; ++adl) {
            const ProceduralMotion m = AdlLibrary::build(adl, model, 12.0);
            QVERIFY(m.duration() > 40.0 && m.duration() < 400.0);
            double lowest = 1e9;
            double highestHip = -1e9;
            for (double t = 0.0; t < m.duration(); t += 0.05) {
                const BodyPose pose = m.pose(t);
                const auto joints = model.jointPositions(pose);
                for (const BodyPoint& p : model.points()) {
                    lowest =
                        std::min(lowest, model.pointPosition(pose, joints, p.segment, p.local).z());
                }
                highestHip = std::max(highestHip, pose.root.z());
            }
            // Nothing sinks into the floor; lying keeps the hip low, stairs raise it.
            QVERIFY2(lowest > -0.06,
                     qPrintable(QString("ADL %1: lowest point %2 m").arg(adl).arg(lowest)));
            if (adl == 9) {
                QVERIFY(highestHip > model.standingHipHeight() + 1.8);
            }
            if (adl == 8) {
                QVERIFY(highestHip > model.standingHipHeight() + 0.2);
            }
        }
    }

    void bvhClipDrivesTheNodes()
    {
        QTemporaryDir dir;
        SimulationOptions o;
        o.bvh = qEnvironmentVariable("INERTIALAB_CMU_DIR").toStdString() + "/111_10.bvh";
        o.seed = 2;
        const double duration = SessionSimulator(o).write(path(dir));
        const json truth = truthOf(path(dir));
        // Frames 1..449 after the rest pose; five repetitions of: into the first pose, still
        // in it, the clip, 1 s held, back to standing, 5 s of rest (3 s after the last).
        const double clip = 448 * (1.0 / 120.0);
        const double repetition = 2 * BvhMotion::kBlendS + BvhMotion::kSettleS + clip + 1.0 + 5.0;
        QVERIFY(std::abs(duration - (truth["lead_in_s"].get<double>() + 5 * repetition - 2.0)) <
                0.02);
        QVERIFY(truth["adl"].is_null());
        const Session s = Session::open(path(dir));
        QVERIFY(!s.manifest().protocol.adl.has_value());
        // Getting up from a chair moves the thigh: its gyro sees more than 30 deg/s.
        const CalibratedStream thigh =
            StreamCalibrator::apply(s.nodes()[0].recording, s.nodes()[0].calibration);
        double peak = 0.0;
        for (const auto& w : thigh.gyr) {
            peak = std::max(peak, w.norm());
        }
        QVERIFY2(peak > 30.0 * std::numbers::pi / 180.0, qPrintable(QString::number(peak)));
    }

    void staticRecordingStreams()
    {
        QTemporaryDir dir;
        std::mt19937_64 rng(3);
        const NodeErrorModel unit = NodeErrorModel::draw(NodeErrorParams{}, rng);
        SessionSimulator::writeStaticRecording(path(dir) / "night.csv", 120.0, unit, 8);
        const std::string text = TextFile::readAll(path(dir) / "night.csv");
        QCOMPARE(std::count(text.begin(), text.end(), '\n'), std::ptrdiff_t(6001));
    }
};

QTEST_APPLESS_MAIN(TstSessionSimulator)
#include "tst_session_simulator.moc"
