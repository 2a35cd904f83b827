// Issue 23: the same motion through another importer gives the same body. A simulated session
// (ground truth behind it) is exported as another logger would write it, made into a session
// with SessionCreator, and its joint angles are compared with the original's.
#include "core/io/ConsensysReader.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/SessionCreator.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cstdio>
#include <fstream>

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
        const double t = static_cast<double>(r.unixStartNs + s.time[i]) / 1e9;
        std::snprintf(line, sizeof line, "%.6f;%.9g;%.9g;%.9g;%.9g;%.9g;%.9g\n", t,
                      s.acc[i].x() / kStandardGravity, s.acc[i].y() / kStandardGravity,
                      s.acc[i].z() / kStandardGravity, s.gyr[i].x() * kDeg, s.gyr[i].y() * kDeg,
                      s.gyr[i].z() * kDeg);
        std::string text = line;
        std::replace(text.begin(), text.end(), '.', ',');
        out << text;
    }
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
        // The common clinical set of seven (sacrum, thighs, shanks, feet), stamped by one
        // clock, walking (ADL 4).
        SimulationOptions o;
        o.adl = 4;
        o.seed = 11;
        o.repetitions = 1;
        o.format = SimulationOptions::Format::Consensys;
        o.locations = {BodyLocation::Pelvis,    BodyLocation::RightThigh, BodyLocation::LeftThigh,
                       BodyLocation::RightCalf, BodyLocation::LeftCalf,   BodyLocation::RightFoot,
                       BodyLocation::LeftFoot};
        o.makeRealistic();
        original_ = dir_.filePath("original").toStdString();
        SessionSimulator(o).write(original_);

        const SessionManifest manifest = SessionManifest::load(original_ / "session.json");
        const std::filesystem::path exports = dir_.filePath("exports").toStdString();
        std::filesystem::create_directories(exports);
        NewSessionPlan plan;
        plan.lengths = manifest.segmentLengths;
        for (const ManifestNode& n : manifest.nodes) {
            const std::filesystem::path file = exports / (std::string(toKey(n.location)) + ".csv");
            writeSpreadsheetCsv(ConsensysReader().read(original_ / n.dataFile), file);
            plan.nodes.push_back({n.location, file, std::nullopt, n.serial, std::nullopt});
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
        const ProcessedSession a = ProcessedSession::open(original_);
        const ProcessedSession b = ProcessedSession::open(imported_);
        const PoseTrack& pa = a.pose({})->pose;
        const PoseTrack& pb = b.pose({})->pose;
        QCOMPARE(pb.size(), pa.size());
        QVERIFY(pa.size() > 1000);
        for (Segment s : {Segment::Pelvis, Segment::RightThigh, Segment::LeftCalf,
                          Segment::RightFoot, Segment::LeftFoot}) {
            QVERIFY(pa.tracked(s));
            QVERIFY(pb.tracked(s));
        }
        QVERIFY(!pb.tracked(Segment::Trunk));
        double worst = 0.0;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            for (JointAngle j : {JointAngle::RightHipFlexion, JointAngle::RightHipAbduction,
                                 JointAngle::LeftHipFlexion, JointAngle::LeftHipAbduction,
                                 JointAngle::RightKneeFlexion, JointAngle::LeftKneeFlexion}) {
                worst = std::max(worst, std::abs(pa.angles[i][j] - pb.angles[i][j]));
            }
        }
        qInfo("worst lower-body joint angle difference: %.4f deg over %zu frames", worst,
              pa.size());
        QVERIFY(worst < 0.5);
    }
};

QTEST_GUILESS_MAIN(TstImportedSessions)
#include "tst_imported_sessions.moc"
