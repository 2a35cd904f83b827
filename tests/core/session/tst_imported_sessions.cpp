// Issue 23: the same motion through another importer gives the same body. A simulated session
// (ground truth behind it) is exported as another logger would write it, made into a session
// with SessionCreator, and its joint angles are compared with the original's.
#include "core/body/NodePlacement.h"
#include "core/io/ApdmWriter.h"
#include "core/io/BodyLocationLabel.h"
#include "core/io/ConsensysReader.h"
#include "core/io/ReaderRegistry.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/SessionCreator.h"
#include "core/simulate/SessionSimulator.h"
#include "tests/support/DotCsvWriter.h"
#include "tests/support/JointAngleDifference.h"
#include "tests/support/MvnxText.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>

using namespace inertialab;

namespace {

/// A Consensys recording as a European spreadsheet logger writes it: semicolons, decimal
/// commas, Unix time in seconds, g and deg/s.
void writeSpreadsheetCsv(const NodeRecording& r, const std::filesystem::path& file)
{
    std::ofstream out(file);
    out << "Unix time (s);Acc X (g);Acc Y (g);Acc Z (g);Gyro X (deg/s);Gyro Y (deg/s);Gyro Z "
           "(deg/s)\n";
    const CalibratedStream& s = *r.physical;
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    char line[256];
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double t = static_cast<double>(r.clockStartNs + s.time[i]) / 1e9;
        std::snprintf(line, sizeof line, "%.6f;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g\n", t,
                      s.acc[i].x() / kStandardGravity, s.acc[i].y() / kStandardGravity,
                      s.acc[i].z() / kStandardGravity, s.gyr[i].x() * kDeg, s.gyr[i].y() * kDeg,
                      s.gyr[i].z() * kDeg);
        std::string text = line;
        std::replace(text.begin(), text.end(), '.', ',');
        out << text;
    }
}

/// The common clinical set of seven (sacrum, thighs, shanks, feet), stamped by one clock,
/// walking (ADL 4), as Consensys exports at `rateHz`.
/// A realistic walk (ADL 4) as Consensys exports.
void simulateWalk(const std::filesystem::path& folder, double rateHz,
                  const std::vector<BodyLocation>& locations = {kLowerBodyLocations.begin(),
                                                                kLowerBodyLocations.end()})
{
    SimulationOptions o;
    o.adl = 4;
    o.seed = 11;
    o.repetitions = 1;
    o.rateHz = rateHz;
    o.format = SimulationOptions::Format::Consensys;
    o.locations = locations;
    o.makeRealistic();
    SessionSimulator(o).write(folder);
}

} // namespace

class TstImportedSessions : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::filesystem::path original_;
    std::filesystem::path imported_;

private slots:
    void initTestCase()
    {
        original_ = dir_.filePath("original").toStdString();
        simulateWalk(original_, 50.0);

        const SessionManifest manifest = SessionManifest::load(original_ / "session.json");
        const std::filesystem::path exports = dir_.filePath("exports").toStdString();
        std::filesystem::create_directories(exports);
        NewSessionPlan plan;
        plan.lengths = manifest.segmentLengths;
        for (const ManifestNode& n : manifest.nodes) {
            const std::filesystem::path file = exports / (std::string(toKey(n.location)) + ".csv");
            writeSpreadsheetCsv(ConsensysReader().read(original_ / n.dataFile), file);
            plan.nodes.push_back({n.location, file, std::nullopt, n.serial, std::nullopt, ""});
        }
        imported_ = dir_.filePath("imported").toStdString();
        const CreatedSession made = SessionCreator::create(plan, imported_);
        QCOMPARE(made.manifest.nodes.size(), std::size_t(7));
        for (const ManifestNode& n : made.manifest.nodes) {
            QVERIFY(n.csvLayout.has_value()); // the guess is kept
            QCOMPARE(n.csvLayout->delimiter, ';');
            QVERIFY(n.csvLayout->decimalComma);
        }
        QVERIFY(std::abs(made.manifest.samplingRateHz - 50.0) < 0.05);
    }

    void theLowerBodySetGivesTheSameAnglesAsTheOriginal()
    {
        QVERIFY(test::worstLowerBodyAngleDifference(original_, imported_) < 0.5);
    }

    void anApdmFileGivesTheSameAnglesAtItsOwnRate_data()
    {
        QTest::addColumn<double>("rateHz");
        QTest::newRow("128 Hz (APDM Opal)") << 128.0;
        QTest::newRow("100 Hz") << 100.0;
    }

    void anApdmFileGivesTheSameAnglesAtItsOwnRate()
    {
        // The seven recordings as one Mobility Lab file, sensors labelled as APDM labels them,
        // float32 samples and microsecond time stamps; each placed where its label says.
        QFETCH(double, rateHz);
        const std::string tag = std::to_string(std::lround(rateHz));
        const std::filesystem::path original =
            dir_.filePath(("consensys" + tag).c_str()).toStdString();
        simulateWalk(original, rateHz);
        const SessionManifest manifest = SessionManifest::load(original / "session.json");
        std::vector<ApdmSensor> sensors;
        for (const ManifestNode& n : manifest.nodes) {
            const NodeRecording r = ConsensysReader().read(original / n.dataFile);
            QVERIFY(std::abs(r.nominalRateHz - rateHz) < 0.01);
            sensors.push_back({"XI-" + std::to_string(900 + n.id),
                               SessionSimulator::apdmLabel(n.location), rateHz, *r.physical,
                               r.clockStartNs});
        }
        const std::filesystem::path file =
            dir_.filePath(("opals" + tag + ".h5").c_str()).toStdString();
        ApdmWriter::write(sensors, file);

        NewSessionPlan plan;
        plan.lengths = manifest.segmentLengths;
        for (const ApdmSensor& s : sensors) {
            const auto location = bodyLocationFromLabel(s.label);
            QVERIFY2(location.has_value(), s.label.c_str());
            NewSessionNode node;
            node.location = *location;
            node.file = file;
            node.sensor = s.id;
            plan.nodes.push_back(node);
        }
        const std::filesystem::path imported = dir_.filePath(("apdm" + tag).c_str()).toStdString();
        const CreatedSession made = SessionCreator::create(plan, imported);
        QCOMPARE(made.manifest.samplingRateHz, rateHz);
        QCOMPARE(made.manifest.nodes.size(), std::size_t(7));
        // One copy of the file for the seven nodes.
        QCOMPARE(std::distance(std::filesystem::directory_iterator(imported / "nodes"),
                               std::filesystem::directory_iterator()),
                 std::ptrdiff_t(1));
        QVERIFY(test::worstLowerBodyAngleDifference(original, imported) < 0.5);
    }

    void anMvnxExportGivesTheSameAngles()
    {
        // What MVN Analyze would export for the seven sensors: each synchronized recording
        // integrated into sensor orientations and free accelerations on the file's one frame
        // grid, the sensors named by Xsens's segments. The reader derives the specific force and
        // angular rate back from them.
        const ProcessedSession original = ProcessedSession::open(original_);
        const SynchronizedSession& synced = original.requireSynced();
        const std::map<BodyLocation, std::string> xsens = {
            {BodyLocation::Pelvis, "Pelvis"},          {BodyLocation::RightThigh, "RightUpperLeg"},
            {BodyLocation::LeftThigh, "LeftUpperLeg"}, {BodyLocation::RightCalf, "RightLowerLeg"},
            {BodyLocation::LeftCalf, "LeftLowerLeg"},  {BodyLocation::RightFoot, "RightFoot"},
            {BodyLocation::LeftFoot, "LeftFoot"}};
        std::vector<test::MvnxSensor> sensors;
        for (const SynchronizedNode& n : synced.nodes) {
            const ManifestNode* m = original.session.manifest().findNode(n.id);
            QVERIFY(m != nullptr);
            sensors.push_back(test::mvnxSensorOf(xsens.at(m->location), n.stream));
        }
        const std::filesystem::path file = dir_.filePath("walk.mvnx").toStdString();
        std::ofstream(file) << test::mvnxText(original.session.manifest().samplingRateHz, sensors,
                                              1'766'000'000'000);
        NewSessionPlan plan;
        plan.lengths = original.session.manifest().segmentLengths;
        for (const NodeRecording& r : ReaderRegistry::instance().readAll(file)) {
            const auto location = bodyLocationFromLabel(r.label);
            QVERIFY2(location.has_value(), r.label.c_str());
            plan.nodes.push_back({*location, file, std::nullopt, "", std::nullopt, r.sensor});
        }
        const std::filesystem::path imported = dir_.filePath("mvnx-session").toStdString();
        const CreatedSession made = SessionCreator::create(plan, imported);
        QCOMPARE(made.manifest.nodes.size(), std::size_t(7));
        QCOMPARE(made.nodes.front().format, std::string("Xsens MVNX"));
        QVERIFY(test::worstLowerBodyAngleDifference(original_, imported) < 0.5);
    }

    void aFullBodyMvnxExportGivesTheSameAngles()
    {
        // Xsens MVN's set without its shoulder nodes, 15 sensors named by Xsens's segments,
        // hands included, at MVN's 60 Hz: every node on its own segment, and all 16 angles.
        const std::map<BodyLocation, std::string> xsens = {
            {BodyLocation::Pelvis, "Pelvis"},
            {BodyLocation::Sternum, "T8"},
            {BodyLocation::Head, "Head"},
            {BodyLocation::RightUpperArm, "RightUpperArm"},
            {BodyLocation::RightLowerArm, "RightForeArm"},
            {BodyLocation::RightHand, "RightHand"},
            {BodyLocation::LeftUpperArm, "LeftUpperArm"},
            {BodyLocation::LeftLowerArm, "LeftForeArm"},
            {BodyLocation::LeftHand, "LeftHand"},
            {BodyLocation::RightThigh, "RightUpperLeg"},
            {BodyLocation::RightCalf, "RightLowerLeg"},
            {BodyLocation::RightFoot, "RightFoot"},
            {BodyLocation::LeftThigh, "LeftUpperLeg"},
            {BodyLocation::LeftCalf, "LeftLowerLeg"},
            {BodyLocation::LeftFoot, "LeftFoot"}};
        std::vector<BodyLocation> locations;
        for (const auto& [location, name] : xsens) {
            locations.push_back(location);
        }
        const std::filesystem::path originalFolder = dir_.filePath("full-body").toStdString();
        simulateWalk(originalFolder, 60.0, locations);
        const ProcessedSession original = ProcessedSession::open(originalFolder);
        std::vector<test::MvnxSensor> sensors;
        for (const SynchronizedNode& n : original.requireSynced().nodes) {
            const ManifestNode* m = original.session.manifest().findNode(n.id);
            QVERIFY(m != nullptr);
            sensors.push_back(test::mvnxSensorOf(xsens.at(m->location), n.stream));
        }
        const std::filesystem::path file = dir_.filePath("full-body.mvnx").toStdString();
        std::ofstream(file) << test::mvnxText(60.0, sensors, 1'766'000'000'000);
        NewSessionPlan plan;
        plan.lengths = original.session.manifest().segmentLengths;
        for (const NodeRecording& r : ReaderRegistry::instance().readAll(file)) {
            const auto location = bodyLocationFromLabel(r.label);
            QVERIFY2(location.has_value(), r.label.c_str());
            QCOMPARE(xsens.at(*location), r.label);
            plan.nodes.push_back({*location, file, std::nullopt, "", std::nullopt, r.sensor});
        }
        const std::filesystem::path imported = dir_.filePath("full-body-mvnx").toStdString();
        QCOMPARE(SessionCreator::create(plan, imported).manifest.nodes.size(), std::size_t(15));
        QVERIFY(test::worstTrackedAngleDifference(originalFolder, imported) < 0.5);
    }

    void aMovellaDotSetGivesTheSameAnglesAt60Hz()
    {
        // One DOT export a sensor, at DOT's 60 Hz, each tagged with its Xsens segment name; the
        // set synced, so SampleTimeFine is one clock, which wraps 3 s after the first start.
        const std::filesystem::path original = dir_.filePath("consensys60").toStdString();
        simulateWalk(original, 60.0);
        const SessionManifest manifest = SessionManifest::load(original / "session.json");
        const std::filesystem::path exports = dir_.filePath("dot").toStdString();
        std::filesystem::create_directories(exports);
        NewSessionPlan plan;
        plan.lengths = manifest.segmentLengths;
        std::int64_t firstStartUs = std::numeric_limits<std::int64_t>::max();
        for (const ManifestNode& n : manifest.nodes) {
            firstStartUs = std::min(
                firstStartUs, ConsensysReader().read(original / n.dataFile).clockStartNs / 1000);
        }
        for (const ManifestNode& n : manifest.nodes) {
            std::string tag = SessionSimulator::apdmLabel(n.location);
            std::erase(tag, ' '); // "Left Upper Leg" -> "LeftUpperLeg", as Xsens names it
            const NodeRecording r = ConsensysReader().read(original / n.dataFile);
            const std::filesystem::path file = exports / ("D4" + std::to_string(n.id) + ".csv");
            const auto firstUs = static_cast<std::uint64_t>(r.clockStartNs / 1000 - firstStartUs) +
                                 (std::uint64_t{1} << 32) - 3'000'000;
            std::ofstream(file) << test::dotCsv(*r.physical, tag, firstUs);
            const NodeRecording read = ReaderRegistry::instance().read(file);
            const auto location = bodyLocationFromLabel(read.label);
            QVERIFY2(location == n.location, read.label.c_str());
            plan.nodes.push_back({*location, file, std::nullopt, "", std::nullopt, ""});
        }
        const std::filesystem::path imported = dir_.filePath("dot-session").toStdString();
        const CreatedSession made = SessionCreator::create(plan, imported);
        QVERIFY(std::abs(made.manifest.samplingRateHz - 60.0) < 0.01);
        QVERIFY(test::worstLowerBodyAngleDifference(original, imported) < 0.5);
    }

    void nodesAtTwoRatesMakeOneSession()
    {
        // The shanks and feet from a 100 Hz set, the pelvis and thighs from the 50 Hz one, of
        // the same motion and clock: the 100 Hz nodes are resampled to the session's 50 Hz.
        const std::filesystem::path fast = dir_.filePath("consensys100-mixed").toStdString();
        simulateWalk(fast, 100.0);
        const SessionManifest slow = SessionManifest::load(original_ / "session.json");
        NewSessionPlan plan;
        plan.lengths = slow.segmentLengths;
        for (const ManifestNode& n : slow.nodes) {
            const bool lower = NodePlacement::segmentOf(n.location) == Segment::RightCalf ||
                               NodePlacement::segmentOf(n.location) == Segment::LeftCalf ||
                               NodePlacement::segmentOf(n.location) == Segment::RightFoot ||
                               NodePlacement::segmentOf(n.location) == Segment::LeftFoot;
            plan.nodes.push_back({n.location, (lower ? fast : original_) / n.dataFile, std::nullopt,
                                  "", std::nullopt, ""});
        }
        const std::filesystem::path mixed = dir_.filePath("mixed").toStdString();
        const CreatedSession made = SessionCreator::create(plan, mixed);
        QVERIFY(std::abs(made.manifest.samplingRateHz - 50.0) < 0.05); // the first node's
        const ProcessedSession a = ProcessedSession::open(original_);
        const ProcessedSession b = ProcessedSession::open(mixed);
        const auto resampled =
            std::count_if(b.sync->nodes.begin(), b.sync->nodes.end(), [](const auto& r) {
                return std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
                    return w.find("resampled to the session's 50") != std::string::npos;
                });
            });
        QCOMPARE(resampled, 4);
        const PoseTrack& pa = a.pose({})->pose;
        const PoseTrack& pb = b.pose({})->pose;
        QVERIFY(std::abs(static_cast<double>(pa.size()) - static_cast<double>(pb.size())) <= 2);
        const std::size_t n = std::min(pa.size(), pb.size());
        double hipWorst = 0.0;
        double kneeSquares = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            for (JointAngle j : {JointAngle::RightHipFlexion, JointAngle::LeftHipFlexion}) {
                hipWorst = std::max(hipWorst, std::abs(pa.angles[i][j] - pb.angles[i][j]));
            }
            for (JointAngle j : {JointAngle::RightKneeFlexion, JointAngle::LeftKneeFlexion}) {
                kneeSquares += std::pow(pa.angles[i][j] - pb.angles[i][j], 2);
            }
        }
        const double kneeRms = std::sqrt(kneeSquares / (2.0 * static_cast<double>(n)));
        qInfo("hip flexion worst difference %.3f deg; knee flexion RMS difference %.3f deg "
              "(its shank at 100 Hz, with its own noise)",
              hipWorst, kneeRms);
        // The 100 Hz shanks are other recordings of the motion (their own noise and drift),
        // so the knees differ by what two recordings do (0.59 deg measured); a resampling that
        // lagged or stretched time would make it degrees.
        QVERIFY(hipWorst < 0.01);
        QVERIFY(kneeRms < 1.0);
    }
};

QTEST_GUILESS_MAIN(TstImportedSessions)
#include "tst_imported_sessions.moc"
