// A new session from recordings anywhere (issue 23): SessionCreator and its rules.
#include "core/Error.h"
#include "core/io/ConsensysWriter.h"
#include "core/session/Session.h"
#include "core/session/SessionCreator.h"
#include "tests/support/TestSessionWriter.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <sys/stat.h>

using namespace inertialab;

namespace {

std::filesystem::path path(const QTemporaryDir& d)
{
    return d.path().toStdString();
}

std::string bytes(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The plan that rebuilds the session TestSessionWriter wrote in `source`, from its files.
NewSessionPlan planFrom(const std::filesystem::path& source, const nlohmann::json& manifest)
{
    NewSessionPlan plan;
    for (const auto& n : manifest["nodes"]) {
        NewSessionNode node;
        node.location = *bodyLocationFromKey(n["location"].get<std::string>());
        node.file = source / n["data"].get<std::string>();
        node.calibration = source / n["calibration"].get<std::string>();
        node.serial = n["serial"].get<std::string>();
        plan.nodes.push_back(node);
    }
    return plan;
}

/// Names in `folder` that a failed creation could have left: none may be there.
std::vector<std::string> leftovers(const std::filesystem::path& folder)
{
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
        names.push_back(e.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

class TstSessionCreator : public QObject {
    Q_OBJECT
private slots:
    void aNewSessionHoldsTheRecordingsAndOpens()
    {
        QTemporaryDir dir;
        const std::filesystem::path source = path(dir) / "source";
        const nlohmann::json manifest = test::TestSessionWriter::write(source, 3, 12.0);
        const std::string before = bytes(source / "nodes/node2.csv");
        NewSessionPlan plan = planFrom(source, manifest);
        plan.subjectId = "P07";
        plan.adl = 4;
        plan.rateHz = 50.0;
        std::vector<std::pair<std::size_t, std::size_t>> steps;
        const CreatedSession made =
            SessionCreator::create(plan, path(dir) / "P07-walk", [&](std::size_t d, std::size_t t) {
                steps.push_back({d, t});
            });

        QCOMPARE(steps.size(), std::size_t(6)); // three read, three placed
        QCOMPARE(steps.back().first, steps.back().second);
        QCOMPARE(made.folder, path(dir) / "P07-walk");
        QVERIFY(made.warnings.empty());
        const Session opened = Session::open(made.folder);
        const Session original = Session::open(source);
        QCOMPARE(opened.nodes().size(), std::size_t(3));
        QCOMPARE(QString::fromStdString(opened.manifest().subjectId), QString("P07"));
        QCOMPARE(*opened.manifest().protocol.adl, 4);
        for (std::size_t i = 0; i < 3; ++i) {
            const SessionNode& a = opened.nodes()[i];
            const SessionNode& b = original.nodes()[i];
            QCOMPARE(a.entry.location, b.entry.location);
            QCOMPARE(a.entry.serial, b.entry.serial);
            QCOMPARE(a.recording.raw->adc, b.recording.raw->adc);
            QCOMPARE(a.recording.raw->counter, b.recording.raw->counter);
            QCOMPARE(a.calibration.gyroZero, b.calibration.gyroZero);
            QCOMPARE(made.nodes[i].samples, std::size_t(600));
            QCOMPARE(made.nodes[i].format, std::string("SHIMMER CSV"));
            QVERIFY(made.nodes[i].rawCounts);
        }
        // Named by location, in the usual folders.
        QCOMPARE(opened.manifest().nodes[0].dataFile,
                 std::filesystem::path("nodes/right_thigh.csv"));
        QCOMPARE(*opened.manifest().nodes[0].calibrationFile,
                 std::filesystem::path("calibration/right_thigh.json"));
        QCOMPARE(bytes(source / "nodes/node2.csv"), before);
        QCOMPARE(leftovers(path(dir)), (std::vector<std::string>{"P07-walk", "source"}));
    }

    void aLinkSharesTheBytesAndACopyDoesNot()
    {
        QTemporaryDir dir;
        const std::filesystem::path source = path(dir) / "source";
        const NewSessionPlan copied = planFrom(source, test::TestSessionWriter::write(source, 2));
        NewSessionPlan linked = copied;
        linked.placement = NewSessionPlan::Placement::Link;
        SessionCreator::create(copied, path(dir) / "copied");
        SessionCreator::create(linked, path(dir) / "linked");
        struct stat original {};
        struct stat link {};
        struct stat copy {};
        QCOMPARE(::stat((source / "nodes/node1.csv").c_str(), &original), 0);
        QCOMPARE(::stat((path(dir) / "linked/nodes/right_thigh.csv").c_str(), &link), 0);
        QCOMPARE(::stat((path(dir) / "copied/nodes/right_thigh.csv").c_str(), &copy), 0);
        QCOMPARE(link.st_ino, original.st_ino);
        QVERIFY(copy.st_ino != original.st_ino);
        QCOMPARE(bytes(path(dir) / "copied/nodes/right_thigh.csv"),
                 bytes(source / "nodes/node1.csv"));
    }

    void aDamagedRecordingIsNamedAndNothingIsWritten()
    {
        QTemporaryDir dir;
        const std::filesystem::path source = path(dir) / "source";
        NewSessionPlan plan = planFrom(source, test::TestSessionWriter::write(source, 3));
        std::ofstream(source / "nodes/node3.csv", std::ios::app) << "41870,2061,20x7,2310,1,1,1\n";
        try {
            SessionCreator::create(plan, path(dir) / "new");
            QFAIL("a damaged recording made a session");
        } catch (const FormatError& e) {
            QCOMPARE(e.file(), source / "nodes/node3.csv");
            QVERIFY(e.position() > 600);
        }
        QCOMPARE(leftovers(path(dir)), std::vector<std::string>{"source"});
    }

    void whatWouldNotOpenIsRefusedBeforeWriting()
    {
        QTemporaryDir dir;
        const std::filesystem::path source = path(dir) / "source";
        const NewSessionPlan good = planFrom(source, test::TestSessionWriter::write(source, 3));
        auto refused = [&](NewSessionPlan plan, const QString& says) {
            try {
                SessionCreator::create(plan, path(dir) / "new");
            } catch (const Error& e) {
                QVERIFY2(QString(e.what()).contains(says), e.what());
                QCOMPARE(leftovers(path(dir)), std::vector<std::string>{"source"});
                return;
            }
            QFAIL(qPrintable("made a session that should say " + says));
        };
        NewSessionPlan plan = good;
        plan.nodes[1].location = plan.nodes[0].location;
        refused(plan, "each place on the body takes one node");
        plan = good;
        plan.nodes[1].file = source / "nodes/../nodes/node1.csv";
        refused(plan, "is given for two nodes");
        plan = good;
        plan.nodes.clear();
        refused(plan, "at least one node");
        plan = good;
        plan.nodes[2].file = source / "nodes/missing.csv";
        refused(plan, "missing.csv");
        plan = good;
        plan.videos.push_back({"front view", source / "nodes/node1.csv"});
        refused(plan, "a view is named with letters");
        plan = good;
        plan.adl = 11;
        refused(plan, "numbered 1 to 10");
        // A folder with files in it is never written into.
        std::filesystem::create_directories(path(dir) / "full");
        std::ofstream(path(dir) / "full/notes.txt") << "mine\n";
        try {
            SessionCreator::create(good, path(dir) / "full");
            QFAIL("wrote into a folder with files");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).contains("not empty"), e.what());
        }
        QCOMPARE(bytes(path(dir) / "full/notes.txt"), std::string("mine\n"));
    }

    void aPhysicalRecordingGivesTheRateAndTakesNoCalibration()
    {
        QTemporaryDir dir;
        CalibratedStream stream;
        std::vector<std::int64_t> unix;
        constexpr std::int64_t kStart = 1'700'000'000'000'000'000;
        for (int i = 0; i < 1024; ++i) {
            const TimeNs t = static_cast<TimeNs>(i) * 19'531'250; // 51.2 Hz
            stream.time.push_back(t);
            stream.acc.emplace_back(0.0, 0.0, kStandardGravity);
            stream.gyr.emplace_back(0.0, 0.0, 0.0);
            unix.push_back(kStart + t);
        }
        const std::filesystem::path file = path(dir) / "Session1_Shimmer_5E2A_Calibrated_SD.csv";
        ConsensysWriter::write(stream, unix, "Shimmer_5E2A", file);
        NewSessionPlan plan;
        plan.nodes.push_back({BodyLocation::Waist, file, std::nullopt, "5E2A", std::nullopt, ""});
        const CreatedSession made = SessionCreator::create(plan, path(dir) / "s");
        QCOMPARE(made.manifest.samplingRateHz, 51.2);
        QVERIFY(!made.nodes[0].rawCounts);
        QVERIFY(std::abs(made.nodes[0].durationS - 1023 / 51.2) < 1e-6);
        QVERIFY(made.warnings.empty());
        QCOMPARE(QString::fromStdString(made.manifest.subjectId), QString("s"));

        plan.nodes[0].calibration = file;
        try {
            SessionCreator::create(plan, path(dir) / "t");
            QFAIL("took a calibration for physical units");
        } catch (const SessionError& e) {
            QVERIFY2(QString(e.what()).contains("applies to raw counts only"), e.what());
        }
    }

    void rawCountsWithoutARateAreSaidToBeAtFiftyHertz()
    {
        QTemporaryDir dir;
        const std::filesystem::path source = path(dir) / "source";
        NewSessionPlan plan = planFrom(source, test::TestSessionWriter::write(source, 1));
        const CreatedSession assumed = SessionCreator::create(plan, path(dir) / "a");
        QCOMPARE(assumed.manifest.samplingRateHz, 50.0);
        QCOMPARE(assumed.warnings.size(), std::size_t(1));
        QVERIFY(QString::fromStdString(assumed.warnings[0]).contains("50 Hz was assumed"));
        plan.rateHz = 102.4;
        const CreatedSession given = SessionCreator::create(plan, path(dir) / "b");
        QCOMPARE(given.manifest.samplingRateHz, 102.4);
        QVERIFY(given.warnings.empty());
        QVERIFY(std::abs(given.nodes[0].durationS - 599 / 102.4) < 1e-9);
    }

    void lengthsFromHeightFollowTheDocumentedRatios()
    {
        const SegmentLengths l = SegmentLengths::fromHeight(1.75);
        // Table 5.3's widths at 1.75 m, and Drillis and Contini's limb shares.
        QVERIFY(std::abs(l.shoulderWidth - 0.394) < 1e-3);
        QVERIFY(std::abs(l.hipWidth - 0.28) < 1e-9);
        QVERIFY(std::abs(l.rightUpperArm - 0.3255) < 1e-9);
        QVERIFY(std::abs(l.leftLowerArm - 0.2555) < 1e-9);
        QVERIFY(std::abs(l.rightThigh - 0.42875) < 1e-9);
        QVERIFY(std::abs(l.leftCalf - 0.4305) < 1e-9);
        QVERIFY(std::abs(l.trunk + l.hipHeight - 0.504) < 1e-9);
        QVERIFY(std::abs(l.hipHeight / (l.trunk + l.hipHeight) - 6.0 / 59.0) < 1e-12);

        QTemporaryDir dir;
        const std::filesystem::path source = path(dir) / "source";
        NewSessionPlan plan = planFrom(source, test::TestSessionWriter::write(source, 1));
        plan.lengths = SegmentLengths::fromHeight(1.62);
        const Session opened = Session::open(SessionCreator::create(plan, path(dir) / "s").folder);
        QVERIFY(std::abs(opened.manifest().segmentLengths.rightCalf - 0.246 * 1.62) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TstSessionCreator)
#include "tst_session_creator.moc"
