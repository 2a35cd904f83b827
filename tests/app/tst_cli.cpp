// Drives inertialab-cli as a user would, through its process boundary.
#include "tests/support/ProcessRun.h"
#include "tests/support/SyntheticRecording.h"
#include "tests/support/TestSessionWriter.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace inertialab;

namespace {

using Run = test::ProcessRun;

Run cli(const QStringList& args)
{
    return test::runProcess(qEnvironmentVariable("INERTIALAB_CLI"), args, false, 120000);
}

} // namespace

class TstCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QVERIFY2(!qEnvironmentVariable("INERTIALAB_CLI").isEmpty(), "set INERTIALAB_CLI");
    }

    void newSessionFromRecordingsAnywhere()
    {
        // Issue 23: a session made from files outside any session, read back by inspect.
        QTemporaryDir dir;
        const std::filesystem::path source = dir.filePath("recordings").toStdString();
        test::TestSessionWriter::write(source, 2, 10.0);
        const QString s = QString::fromStdString(source.string());
        const QString out = dir.filePath("P07");
        Run r = cli({"new-session", "-o", out, "--node", "right_thigh=" + s + "/nodes/node1.csv",
                     "--node", "right_upper_arm=" + s + "/nodes/node2.csv", "--calibration",
                     "right_thigh=" + s + "/calibration/node1.json", "--height", "175", "--length",
                     "trunk=50", "--rate", "50", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject made = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(made["placement"].toString(), QString("copied"));
        const QJsonArray nodes = made["nodes"].toArray();
        QCOMPARE(nodes.size(), 2);
        QCOMPARE(nodes[0].toObject()["data"].toString(), QString("nodes/right_thigh.csv"));
        QCOMPARE(nodes[1].toObject()["samples"].toInt(), 500);
        QCOMPARE(nodes[1].toObject()["file_units"].toString(), QString("ADC counts"));
        // The second node has no calibration: opening says so.
        QCOMPARE(made["warnings"].toArray().size(), 1);
        r = cli({"inspect", out, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject inspected = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(inspected["subject"].toString(), QString("P07"));
        QCOMPARE(inspected["nodes"].toArray().size(), 2);
        std::ifstream manifest(dir.filePath("P07/session.json").toStdString());
        const auto json = nlohmann::json::parse(manifest);
        QCOMPARE(json["subject"]["segment_lengths_cm"]["trunk"].get<double>(), 50.0);
        QVERIFY(std::abs(json["subject"]["segment_lengths_cm"]["right_thigh"].get<double>() -
                         0.245 * 175) < 1e-9);

        // Usage and refusals: a sentence, status 1 or 2, and no folder.
        r = cli(
            {"new-session", "-o", dir.filePath("bad"), "--node", "knee=" + s + "/nodes/node1.csv"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("names the location 'knee'; the locations are right_thigh"), r.err);
        r = cli(
            {"new-session", "-o", dir.filePath("bad"), "--node", "waist=" + s + "/nodes/none.csv"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("none.csv"), r.err);
        r = cli({"new-session", "-o", dir.filePath("bad"), "--node",
                 "waist=" + s + "/nodes/node1.csv", "--copy", "--link"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--copy and --link exclude each other"), r.err);
        r = cli({"new-session", "-o", dir.filePath("bad")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("--node LOCATION=FILE once a node, or --sensors FILE"), r.err);
        QVERIFY(!QFileInfo::exists(dir.filePath("bad")));
        r = cli({"new-session", "-o", out, "--node", "waist=" + s + "/nodes/node1.csv"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("is there already and is not empty"), r.err);
    }

    void newSessionFromAnApdmFile()
    {
        // Issue 23: the seven-sensor clinical set at 128 Hz in one Mobility Lab file, each
        // sensor placed where its label says, synchronized by the shared clock.
        QTemporaryDir dir;
        const QString sim = dir.filePath("sim");
        Run r = cli({"simulate", "--adl", "4", "--repetitions", "1", "--locations", "lower-body",
                     "--format", "apdm", "--rate", "128", "-o", sim});
        QCOMPARE(r.exitCode, 0);
        const QString file = sim + "/nodes/opals.h5";
        const QString out = dir.filePath("P08");
        r = cli({"new-session", "-o", out, "--sensors", file, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject made = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(made["sampling_rate_hz"].toDouble(), 128.0);
        const QJsonArray nodes = made["nodes"].toArray();
        QCOMPARE(nodes.size(), 7);
        QStringList locations;
        for (const auto& n : nodes) {
            const QJsonObject o = n.toObject();
            QCOMPARE(o["format"].toString(), QString("APDM HDF5"));
            QCOMPARE(o["file_units"].toString(), QString("m/s^2, rad/s"));
            QCOMPARE(o["data"].toString(), QString("nodes/sensors-1.h5"));
            QVERIFY(o["sensor"].toString().startsWith("XI-"));
            locations << o["location"].toString();
        }
        locations.sort();
        QCOMPARE(locations, QStringList({"left_calf", "left_foot", "left_thigh", "pelvis",
                                         "right_calf", "right_foot", "right_thigh"}));
        r = cli({"sync", out});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.count("shared_clock"), 6); // the seventh is the reference

        // One sensor by its label; a name the file has not; a file of several without one.
        r = cli({"new-session", "-o", dir.filePath("one"), "--node",
                 "left_foot=" + file + ":left foot", "--json"});
        QCOMPARE(r.exitCode, 0);
        r = cli(
            {"new-session", "-o", dir.filePath("bad"), "--node", "left_foot=" + file + ":XI-9"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("has no sensor 'XI-9'; its sensors are XI-"), r.err);
        r = cli({"new-session", "-o", dir.filePath("bad"), "--node", "left_foot=" + file});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("holds 7 sensors") && r.err.contains("FILE:SENSOR"), r.err);
        QVERIFY(!QFileInfo::exists(dir.filePath("bad")));

        // --csv-layout is for CSV recordings: a file of one Opal beside it is still read as
        // APDM.
        const QString one = dir.filePath("one-opal");
        r = cli({"simulate", "--adl", "4", "--repetitions", "1", "--locations", "left_foot",
                 "--format", "apdm", "--rate", "128", "-o", one});
        QCOMPARE(r.exitCode, 0);
        const QString layout = dir.filePath("layout.json");
        QFile f(layout);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"time": {"column": "t", "unit": "s"},
                    "accelerometer": {"columns": ["ax", "ay", "az"], "unit": "g"},
                    "gyroscope": {"columns": ["gx", "gy", "gz"], "unit": "deg/s"}})");
        f.close();
        r = cli({"new-session", "-o", dir.filePath("with-layout"), "--csv-layout", layout, "--node",
                 "left_foot=" + one + "/nodes/opals.h5", "--json"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(r.out)["nodes"][0]["format"].toString(),
                 QString("APDM HDF5"));

        // A CSV whose columns no guess names: the sentence says what is missing and how to
        // give it, not that it is a SHIMMER log with the wrong header.
        const QString unknown = dir.filePath("logger.csv");
        QFile u(unknown);
        QVERIFY(u.open(QIODevice::WriteOnly));
        u.write("c1,c2,c3,c4,c5,c6,c7\n");
        for (int i = 0; i < 50; ++i) {
            u.write(QByteArray::number(i * 0.01) + ",0,0,1,0.5,0,0\n");
        }
        u.close();
        r = cli({"new-session", "-o", dir.filePath("unknown"), "--node", "waist=" + unknown});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("logger.csv") && r.err.contains("cannot read unaided") &&
                     r.err.contains("--csv-layout"),
                 r.err);
        QVERIFY(!QFileInfo::exists(dir.filePath("unknown")));
    }

    void inspectJson()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 4, 10.0);
        const Run r = cli({"inspect", dir.path(), "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        const QJsonArray nodes = root["nodes"].toArray();
        QCOMPARE(nodes.size(), 4);
        QCOMPARE(nodes[0].toObject()["id"].toInt(), 1);
        QCOMPARE(nodes[0].toObject()["location"].toString(), QString("right_thigh"));
        QCOMPARE(nodes[3].toObject()["samples"].toInt(), 500);
        QVERIFY(std::abs(nodes[3].toObject()["duration_s"].toDouble() - 9.98) < 1e-3);
        QCOMPARE(nodes[3].toObject()["missing_samples"].toInt(), 0);
        QCOMPARE(root["adl"].toInt(), 6);
    }

    void aRecordingCutOffMidLineOpensWithAWarning()
    {
        // Issue 21: the battery of node 2 died while it wrote its last line.
        QTemporaryDir dir;
        const nlohmann::json manifest = test::TestSessionWriter::write(dir.path().toStdString());
        const std::filesystem::path file =
            dir.path().toStdString() /
            std::filesystem::path(manifest["nodes"][1]["data"].get<std::string>());
        std::string text;
        {
            std::ifstream in(file, std::ios::binary);
            text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        const auto lines = std::count(text.begin(), text.end(), '\n');
        text.resize(text.size() - 10); // into the last line, its newline gone
        std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
        const Run r = cli({"inspect", dir.path(), "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        const QJsonObject node = root["nodes"].toArray()[1].toObject();
        QCOMPARE(node["cut_off_line"].toInteger(), static_cast<qint64>(lines));
        QCOMPARE(node["samples"].toInt(), static_cast<int>(lines) - 2); // header and cut line
        QVERIFY(root["nodes"].toArray()[0].toObject()["cut_off_line"].isNull());
        const QString warnings = QJsonDocument(root["warnings"].toArray()).toJson();
        QVERIFY2(warnings.contains("was cut off mid-write"), qPrintable(warnings));
        // And the commands that process it go on (with the warning).
        const Run sync = cli({"sync", dir.path()});
        QVERIFY2(sync.exitCode == 0, sync.err.constData());
    }

    void nobodyMovingIsASessionWithoutCandidates()
    {
        // Quiet standing: ten nodes that never move. Synchronized by the counters with a
        // warning, no near-fall candidate, exit 0 (issue 19: it used to be "never moves").
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 10, 12.0);
        const Run r = cli({"near-falls", dir.path(), "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(root["candidates"].toArray().size(), 0);
        QVERIFY(root["duration_s"].toDouble() > 7.0);
        const QJsonArray warnings = root["sync_warnings"].toArray();
        QCOMPARE(warnings.size(), 9); // every node but the reference
        QVERIFY(warnings[0].toString().contains("no node moves"));
        QVERIFY(r.err.contains("warning: node 1 (right thigh"));
    }

    void inspectTable()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 2, 10.0, false);
        const Run r = cli({"inspect", dir.path()});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("right upper arm"));
        QVERIFY(r.out.contains("factory defaults"));
        QVERIFY(r.out.contains("warning: node 1 (right thigh) has no calibration file"));
    }

    void calibrateWritesFile()
    {
        QTemporaryDir dir;
        test::SyntheticRecording rec(50.0, 3);
        for (int axis = 0; axis < 3; ++axis) {
            for (const double level : {2311.0, 1785.0}) {
                std::array<double, 6> v = {2048, 2048, 2048, 1840, 1845, 1838};
                v[static_cast<std::size_t>(axis)] = level;
                rec.hold(v, 8.0, 1.0);
                rec.move(2.0);
            }
        }
        const QString input = dir.filePath("cal.csv");
        test::SyntheticRecording::writeCsv(rec.stream(), input.toStdString());
        const QString output = dir.filePath("node1.json");
        const Run r = cli({"calibrate", input, "-o", output, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject cal = QJsonDocument::fromJson(r.out).object()["calibration"].toObject();
        const QJsonArray zero = cal["gyroscope"].toObject()["zero_level_counts"].toArray();
        QVERIFY(std::abs(zero[1].toDouble() - 1845.0) < 0.2);
        QVERIFY(QFile::exists(output));
        const Run table = cli({"calibrate", input, "-o", output});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("Found 6 still poses"));
    }

    void outputsNeverLandOnInputs()
    {
        // Issue 22: calibrate X -o X, or an export over a node's recording, replaced raw data.
        QTemporaryDir dir;
        const QString session = dir.filePath("s");
        QCOMPARE(cli({"simulate", "--adl", "8", "--seed", "5", "-o", session}).exitCode, 0);
        const QString recording = session + "/calibration/node1-recording.csv";
        const QString data = session + "/nodes/node1.csv";
        auto bytes = [](const QString& f) {
            QFile file(f);
            return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
        };
        const QByteArray recordingBefore = bytes(recording);
        const QByteArray dataBefore = bytes(data);
        QVERIFY(!recordingBefore.isEmpty() && !dataBefore.isEmpty());
        Run r = cli({"calibrate", recording, "-o", recording});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("never writes over its inputs"), r.err.constData());
        r = cli({"calibrate", recording, "-o", data});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("a session's raw data"), r.err.constData());
        r = cli({"annotations", session, "--export", data});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("raw data"), r.err.constData());
        r = cli({"annotations", session, "--export", session + "/session.json"});
        QCOMPARE(r.exitCode, 1);
        QCOMPARE(bytes(recording), recordingBefore);
        QCOMPARE(bytes(data), dataBefore);
        // A file of the session's own outputs, or elsewhere, is written as before.
        QCOMPARE(cli({"calibrate", recording, "-o", dir.filePath("node1.json")}).exitCode, 0);
        QCOMPARE(cli({"annotations", session, "--export", dir.filePath("a.csv")}).exitCode, 0);
    }

    void driftJson()
    {
        QTemporaryDir dir;
        test::SyntheticRecording rec(50.0, 4);
        rec.hold({2060, 2048, 2311, 1836, 1843, 1850}, 600.0, 1.0, {6.0, 0, 0, -3.0, 0, 0});
        const QString input = dir.filePath("night.csv");
        test::SyntheticRecording::writeCsv(rec.stream(), input.toStdString());
        const Run r = cli({"drift", input, "--window", "30", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray ch = QJsonDocument::fromJson(r.out).object()["channels"].toArray();
        QCOMPARE(ch.size(), 6);
        QCOMPARE(ch[0].toObject()["channel"].toString(), QString("accel_x"));
        QVERIFY(std::abs(ch[0].toObject()["slope_counts_per_hour"].toDouble() - 6.0) < 0.5);
        QVERIFY(std::abs(ch[3].toObject()["slope_counts_per_hour"].toDouble() + 3.0) < 0.5);
        const Run table = cli({"drift", input});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("gyro_z"));
    }

    void errorsExitNonZeroWithSentence_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("phrase");
        QTest::newRow("no session")
            << QStringList{"inspect", "/nonexistent/session"} << "no session folder here";
        QTest::newRow("missing file")
            << QStringList{"drift", "/nonexistent/night.csv"} << "/nonexistent/night.csv";
        QTest::newRow("no command") << QStringList{} << "";
    }
    void errorsExitNonZeroWithSentence()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, phrase);
        const Run r = cli(args);
        QVERIFY(r.exitCode > 0);
        QVERIFY2(QString::fromUtf8(r.err).contains(phrase), r.err.constData());
    }

    void usageErrorsExitTwoWithTheErrorFormat_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("phrase");
        QTest::newRow("unknown option")
            << QStringList{"inspect", "x", "--frobnicate"} << "--frobnicate";
        QTest::newRow("missing argument") << QStringList{"inspect"} << "SESSION";
        QTest::newRow("unknown command") << QStringList{"inspekt"} << "inspekt";
        QTest::newRow("out of range")
            << QStringList{"near-falls", "x", "--alpha-factor", "500"} << "500";
        // It printed the largest double as the limit, all 309 digits.
        QTest::newRow("not positive") << QStringList{"drift", "x", "--window", "-1"}
                                      << "--window: expected a number greater than 0, not -1";
    }
    void usageErrorsExitTwoWithTheErrorFormat()
    {
        // Issue 22: usage errors exited 105-109 (CLI11's own codes), without "error:".
        QFETCH(QStringList, args);
        QFETCH(QString, phrase);
        const Run r = cli(args);
        QCOMPARE(r.exitCode, 2);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.startsWith("error: ") && err.contains(phrase), r.err.constData());
        QVERIFY(err.contains("--help"));
        QVERIFY2(err.size() < 300, r.err.constData());
        const Run help = cli({"inspect", "--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("SESSION"));
    }

    void demoSessionIsTheAdl10Sequence()
    {
        const Run r = cli({"inspect", qEnvironmentVariable("INERTIALAB_DEMO"), "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(root["adl"].toInt(), 10);
        QCOMPARE(root["nodes"].toArray().size(), 10);
        QVERIFY(root["warnings"].toArray().isEmpty()); // every node calibrated
        for (const auto& node : root["nodes"].toArray()) {
            QVERIFY(node.toObject()["duration_s"].toDouble() > 60.0);
        }
    }

    void simulateIsDeterministic()
    {
        QTemporaryDir dir;
        const Run a =
            cli({"simulate", "--adl", "7", "--seed", "42", "-o", dir.filePath("a"), "--json"});
        const Run b = cli({"simulate", "--adl", "7", "--seed", "42", "-o", dir.filePath("b")});
        QCOMPARE(a.exitCode, 0);
        QCOMPARE(b.exitCode, 0);
        const QJsonArray sessions = QJsonDocument::fromJson(a.out).object()["sessions"].toArray();
        QCOMPARE(sessions[0].toObject()["adl"].toInt(), 7);
        QFile fa(dir.filePath("a/nodes/node2.csv"));
        QFile fb(dir.filePath("b/nodes/node2.csv"));
        QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
        QCOMPARE(fa.readAll(), fb.readAll());
        const Run bad = cli({"simulate", "--adl", "11", "-o", dir.filePath("c")});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("--adl must be a thesis ADL number from 1 to 10"));

        // Issue 22: simulate over a session overwrote its files; a failing BVH clip left a
        // half-written folder. Now the session is written whole or not at all.
        const Run over = cli({"simulate", "--adl", "5", "--seed", "1", "-o", dir.filePath("a")});
        QCOMPARE(over.exitCode, 1);
        QVERIFY2(over.err.contains("not empty"), over.err.constData());
        fa.seek(0);
        fb.seek(0);
        QCOMPARE(fa.readAll(), fb.readAll()); // untouched
        const QString clip = dir.filePath("broken.bvh");
        QFile bvh(clip);
        QVERIFY(bvh.open(QIODevice::WriteOnly));
        bvh.write("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition "
                  "Zposition Zrotation Xrotation Yrotation\n}\nMOTION\nFrames: 3\nFrame Time: "
                  "0.0083\n0 0 0 0 0\n");
        bvh.close();
        const Run broken = cli({"simulate", "--bvh", clip, "-o", dir.filePath("from-bvh")});
        QCOMPARE(broken.exitCode, 1);
        QVERIFY(!QFileInfo::exists(dir.filePath("from-bvh")));
        QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
                 QStringList({"a", "b", "broken.bvh"}));
    }

    void syncReportsDelaysAgainstTruthAndKeepsTheReport()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath("s");
        QCOMPARE(cli({"simulate", "--adl", "8", "--seed", "5", "-o", session}).exitCode, 0);
        const Run r = cli({"sync", session, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        const QJsonArray nodes = root["nodes"].toArray();
        QCOMPARE(nodes.size(), 10);
        QFile truthFile(session + "/ground_truth/truth.json");
        QVERIFY(truthFile.open(QIODevice::ReadOnly));
        const QJsonArray truth =
            QJsonDocument::fromJson(truthFile.readAll()).object()["nodes"].toArray();
        int zeroDelays = 0;
        for (int i = 0; i < nodes.size(); ++i) {
            const QJsonObject n = nodes[i].toObject();
            const QJsonObject t = truth[i].toObject();
            QCOMPARE(n["id"].toInt(), t["id"].toInt());
            QCOMPARE(n["delay_samples"].toInt(), t["start_delay_samples"].toInt());
            QVERIFY(std::abs(n["motion_start_sample"].toInt() - t["motion_start_sample"].toInt()) <=
                    2);
            QCOMPARE(n["method"].toString(),
                     QString(n["location"].toString() == "waist" ? "reference" : "timestamps"));
            zeroDelays += n["delay_samples"].toInt() == 0 ? 1 : 0;
        }
        QCOMPARE(zeroDelays, 1); // relative to the node that started first
        // The report is kept with the session's processing results, not beside the raw data.
        QFile kept(session + "/processing/sync.json");
        QVERIFY(kept.open(QIODevice::ReadOnly));
        QCOMPARE(QJsonDocument::fromJson(kept.readAll()).object()["nodes"].toArray().size(), 10);
        // The table names the thesis's Table 6.1.
        const Run table = cli({"sync", session, "--no-save"});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.contains("Table 6.1"));
        QVERIFY(table.out.contains("timestamps"));
    }

    void writesNeverFollowALinkOutOfTheSession()
    {
        // Issue 22: a processing folder that is a link was followed: sync wrote sync.json
        // outside the session.
        QTemporaryDir dir;
        const QString session = dir.filePath("s");
        QCOMPARE(cli({"simulate", "--adl", "8", "--seed", "5", "-o", session}).exitCode, 0);
        const std::filesystem::path elsewhere = dir.filePath("elsewhere").toStdString();
        std::filesystem::create_directory(elsewhere);
        std::filesystem::create_directory_symlink(elsewhere, session.toStdString() + "/processing");
        const Run r = cli({"sync", session});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("processing is a link"), r.err.constData());
        QVERIFY(std::filesystem::is_empty(elsewhere));
        // Reading through it is harmless, and --no-save writes nothing.
        QCOMPARE(cli({"sync", session, "--no-save"}).exitCode, 0);
        QCOMPARE(cli({"inspect", session}).exitCode, 0);
        QVERIFY(std::filesystem::is_empty(elsewhere));
    }

    void nearFallsAreFoundAndScoredAgainstTheTruth()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath("s");
        QCOMPARE(cli({"simulate", "--adl", "4", "--seed", "8", "--near-falls", "2", "-o", session})
                     .exitCode,
                 0);
        const Run r = cli({"near-falls", session, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(root["candidates"].toArray().size(), 2);
        QCOMPARE(root["truth"].toObject()["near_falls"].toInt(), 2);
        QCOMPARE(root["truth"].toObject()["found"].toInt(), 2);
        QCOMPARE(root["truth"].toObject()["false_candidates"].toInt(), 0);
        QVERIFY(root["candidates"].toArray()[0].toObject()["reason"].toString().contains(
            "Upright again"));
        // ADL 3 rests seated: no near-falls can be simulated there, and the sentence says why.
        const Run seated =
            cli({"simulate", "--adl", "3", "--near-falls", "1", "-o", dir.filePath("t")});
        QVERIFY(seated.exitCode != 0);
        QVERIFY2(seated.err.contains("rests seated"), seated.err.constData());
    }

    void annotationsAreProposedSavedAndExported()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath("s");
        QCOMPARE(cli({"simulate", "--adl", "5", "--seed", "9", "--near-falls", "1", "-o", session})
                     .exitCode,
                 0);
        const QString eaf = dir.filePath("s.eaf");
        const QString csv = dir.filePath("s.csv");
        Run r = cli({"annotations", session, "--propose", "repetitions", "--propose", "near-falls",
                     "--export", eaf, "--export", csv, "--json"});
        QCOMPARE(r.exitCode, 0);
        QJsonObject root = QJsonDocument::fromJson(r.out).object();
        QVERIFY(root["saved"].toBool());
        QCOMPARE(root["annotations"].toArray().size(), 5 + 1);
        QVERIFY(QFile::exists(session + "/processing/annotations.json"));
        QVERIFY(QFile::exists(eaf) && QFile::exists(csv));
        // Proposing again replaces the proposals instead of adding to them.
        r = cli({"annotations", session, "--propose", "repetitions", "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out).object()["annotations"].toArray().size(), 6);
        // An ELAN file read into another session brings the same annotations.
        const QString other = dir.filePath("o");
        QCOMPARE(cli({"simulate", "--adl", "5", "--seed", "9", "-o", other}).exitCode, 0);
        r = cli({"annotations", other, "--import", eaf, "--no-save", "--json"});
        QCOMPARE(r.exitCode, 0);
        root = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(root["annotations"].toArray().size(), 6);
        QVERIFY(!root["saved"].toBool());
        QVERIFY(!QFile::exists(other + "/processing/annotations.json"));
        const Run bad = cli({"annotations", other, "--export", dir.filePath("x.txt")});
        QVERIFY(bad.exitCode != 0);
        QVERIFY2(bad.err.contains(".eaf (ELAN), .csv and .json"), bad.err.constData());

        // Issue 22: a vocabulary without the ADL labels said neither which file nor what to do.
        QFile saved(session + "/processing/annotations.json");
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QJsonObject file = QJsonDocument::fromJson(saved.readAll()).object();
        saved.close();
        QJsonArray kept;
        for (const auto& v : file["vocabulary"].toArray()) {
            if (!v.toObject()["value"].toString().startsWith("ADL")) {
                kept.append(v);
            }
        }
        QJsonArray unlabelled;
        for (const auto& a : file["annotations"].toArray()) {
            if (!a.toObject()["label"].toString().startsWith("ADL")) {
                unlabelled.append(a);
            }
        }
        file["vocabulary"] = kept;
        file["annotations"] = unlabelled;
        QVERIFY(saved.open(QIODevice::WriteOnly | QIODevice::Truncate));
        saved.write(QJsonDocument(file).toJson());
        saved.close();
        const Run noAdl = cli({"annotations", session, "--propose", "repetitions"});
        QVERIFY(noAdl.exitCode != 0);
        QVERIFY2(noAdl.err.contains("processing/annotations.json: the vocabulary has no label "
                                    "\"ADL 5\"") &&
                     noAdl.err.contains("to its \"vocabulary\" list"),
                 noAdl.err.constData());
    }

    void syncNamesANodeThatNeverMoves()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath("s");
        QCOMPARE(cli({"simulate", "--adl", "6", "--seed", "2", "-o", session}).exitCode, 0);
        // Replace the right calf's file with one of the same length that stays still.
        QFile f(session + "/nodes/node8.csv");
        QVERIFY(f.open(QIODevice::ReadOnly));
        QList<QByteArray> lines = f.readAll().split('\n');
        f.close();
        const QList<QByteArray> first = lines[1].split(',');
        for (int i = 2; i < lines.size(); ++i) {
            QList<QByteArray> cells = lines[i].split(',');
            if (cells.size() == 7) {
                for (int c = 1; c < 7; ++c) {
                    cells[c] = first[c];
                }
                lines[i] = cells.join(',');
            }
        }
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(lines.join('\n'));
        f.close();
        const Run r = cli({"sync", session});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("nodes/node8.csv") && r.err.contains("never moves"),
                 r.err.constData());
        QVERIFY(!QFile::exists(session + "/processing/sync.json"));
    }

    void benchmarkBroadPrintsMeanInclinationError()
    {
        const QString data = QStringLiteral(INERTIALAB_TEST_DATA) + "/broad/";
        const Run r = cli({"benchmark", "broad", data + "24_disturbed_tapping_A.hdf5",
                           data + "07_undisturbed_fast_rotation_B.hdf5", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(root["trials"].toArray().size(), 2);
        const double mean =
            root["mean"].toObject()["exact"].toObject()["inclination_rmse_deg"].toDouble();
        // The two trials' figures (1.923 and 3.549 deg; docs/algorithms.md) averaged.
        QVERIFY2(std::abs(mean - 2.736) < 0.01, qPrintable(QString::number(mean)));
        const Run bad = cli({"benchmark", "broad", data + "README.md"});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("README.md") && bad.err.contains("not an HDF5 file"));
        const Run unknown = cli(
            {"benchmark", "broad", data + "24_disturbed_tapping_A.hdf5", "--estimator", "magic"});
        QCOMPARE(unknown.exitCode, 1);
        QVERIFY(unknown.err.contains("unknown orientation estimator"));
    }

    void benchmarkSessionsScoresEveryNodeAgainstTheTruth()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath("adl6");
        QCOMPARE(cli({"simulate", "--adl", "6", "--seed", "3", "-o", session}).exitCode, 0);
        const Run r =
            cli({"benchmark", "sessions", session, "--estimator", "filter,smoother", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        const QJsonObject results = root["sessions"].toArray()[0].toObject()["results"].toObject();
        QCOMPARE(results["smoother"].toObject()["nodes"].toArray().size(), 10);
        const double filter =
            root["mean"].toObject()["filter"].toObject()["inclination_rmse_deg"].toDouble();
        const double smoother =
            root["mean"].toObject()["smoother"].toObject()["inclination_rmse_deg"].toDouble();
        QVERIFY2(smoother > 0.1 && smoother < filter && filter < 1.5,
                 qPrintable(QString("%1 %2").arg(filter).arg(smoother)));
        // A session without ground truth: one sentence, exit 1.
        QDir(session + "/ground_truth").removeRecursively();
        const Run bad = cli({"benchmark", "sessions", session});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY2(bad.err.contains("no ground_truth/truth.json"), bad.err.constData());
    }

    void evaluateScoresThePoseAgainstTheTruth()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath("adl2");
        QCOMPARE(cli({"simulate", "--adl", "2", "--seed", "5", "-o", session}).exitCode, 0);
        const Run r = cli({"evaluate", session, "--estimator", "smoother", "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject root = QJsonDocument::fromJson(r.out).object();
        const double mean = root["mean_joint_angle_rmse_deg"].toDouble();
        QVERIFY2(mean > 0.05 && mean < 2.5, qPrintable(QString::number(mean)));
        QCOMPARE(root["joint_angle_rmse_deg"].toObject().size(), 16);
        QVERIFY(root["joint_angle_rmse_deg"].toObject().contains("right_knee_flexion"));
        // The thesis's ten have no foot or hand nodes: every angle but the ankles' and the
        // wrists' is tracked.
        const QJsonArray tracked = root["tracked_joint_angles"].toArray();
        QCOMPARE(tracked.size(), 12);
        QVERIFY(!tracked.contains("right_ankle_dorsiflexion"));
        QVERIFY(!tracked.contains("left_wrist_flexion"));
        QCOMPARE(root["segments"].toArray().size(), 15);
        // A user's correction in processing/mounting.json is used: tilting the right thigh's
        // node by 20 deg makes that hip's flexion worse.
        QDir().mkpath(session + "/processing");
        std::ofstream((session + "/processing/mounting.json").toStdString())
            << R"({"schema_version": 1, "nodes": [{"id": 1, "pitch_deg": 20}]})";
        const Run tilted = cli({"evaluate", session, "--json"});
        QCOMPARE(tilted.exitCode, 0);
        const QJsonObject t = QJsonDocument::fromJson(tilted.out).object();
        QVERIFY(t["mean_joint_angle_rmse_deg"].toDouble() > mean);
        QVERIFY(t["joint_angle_rmse_deg"].toObject()["right_hip_flexion"].toDouble() >
                root["joint_angle_rmse_deg"].toObject()["right_hip_flexion"].toDouble() + 1.0);
        const Run thesis = cli({"evaluate", session, "--thesis-mounting", "--root", "feet"});
        QCOMPARE(thesis.exitCode, 0);
        QVERIFY(thesis.out.contains("Mean RMSE of the tracked joint angles"));
        const Run unknown = cli({"evaluate", session, "--estimator", "magic"});
        QCOMPARE(unknown.exitCode, 1);
        QVERIFY(unknown.err.contains("unknown orientation estimator"));
    }

    void badCellIsReportedWithLine()
    {
        QTemporaryDir dir;
        const QString input = dir.filePath("bad.csv");
        std::ofstream(input.toStdString()) << "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,"
                                              "gyro_z\n1,2,3,4,5,6,7\n2,3,4,5,6,7,9999\n";
        const Run r = cli({"calibrate", input, "-o", dir.filePath("out.json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("bad.csv, line 3: the gyro_z value 9999 is outside"),
                 r.err.constData());
        QVERIFY(!QFile::exists(dir.filePath("out.json")));
    }
};

QTEST_GUILESS_MAIN(TstCli)
#include "tst_cli.moc"
