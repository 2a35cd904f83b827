#include "core/Error.h"
#include "core/session/Session.h"
#include "tests/support/TestSessionWriter.h"

#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <future>
#include <sys/stat.h>
#include <unistd.h>

using namespace inertialab;
using nlohmann::json;

class TstSession : public QObject {
    Q_OBJECT
private:
    static std::filesystem::path path(const QTemporaryDir& d) { return d.path().toStdString(); }

private slots:
    void opensValidSession()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 3, 12.0);
        std::size_t calls = 0;
        const Session s = Session::open(path(dir), [&](std::size_t done, std::size_t total) {
            ++calls;
            QCOMPARE(total, std::size_t(3));
            QCOMPARE(done, calls);
        });
        QCOMPARE(calls, std::size_t(3));
        QCOMPARE(s.nodes().size(), std::size_t(3));
        QCOMPARE(QString::fromStdString(s.manifest().subjectId), QString("S01"));
        QCOMPARE(*s.manifest().protocol.adl, 6);
        QCOMPARE(s.nodes()[0].entry.location, BodyLocation::RightThigh);
        QCOMPARE(s.nodes()[2].entry.id, 3);
        QCOMPARE(s.nodes()[0].recording.size(), std::size_t(600));
        QCOMPARE(s.nodes()[1].calibration.gyroZero[0], 1844.0);
        QVERIFY(!s.nodes()[0].calibration.factoryDefaults);
        QVERIFY(s.warnings().empty());
        // Table 5.3 defaults for lengths the manifest leaves out, metres.
        QCOMPARE(s.manifest().segmentLengths.leftCalf, 0.43);
        QCOMPARE(s.manifest().segmentLengths.rightCalf, 0.425);
        // The manifest file itself also opens the session.
        QCOMPARE(Session::open(path(dir) / "session.json").nodes().size(), std::size_t(3));
    }

    void warnsAboutFactoryDefaults()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 2, 5.0, false);
        const Session s = Session::open(path(dir));
        QVERIFY(s.nodes()[0].calibration.factoryDefaults);
        QCOMPARE(s.warnings().size(), std::size_t(2));
        QVERIFY(QString::fromStdString(s.warnings()[0]).contains("factory defaults"));
    }

    void manifestRoundTrips()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 2, 5.0);
        const SessionManifest m = SessionManifest::load(path(dir) / "session.json");
        const SessionManifest again = SessionManifest::parse(m.toJson().dump(), "again.json");
        QCOMPARE(again.nodes.size(), m.nodes.size());
        QCOMPARE(again.nodes[1].dataFile, m.nodes[1].dataFile);
        QCOMPARE(again.segmentLengths.trunk, m.segmentLengths.trunk);
        QCOMPARE(*again.protocol.adl, 6);
    }

    void rejects_data()
    {
        QTest::addColumn<QString>("pointer"); // JSON pointer to change ("" = none)
        QTest::addColumn<QString>("value");   // JSON value to put there ("DELETE" removes it)
        QTest::addColumn<QString>("phrase");
        QTest::addColumn<QString>("file"); // which file the error must name
        QTest::newRow("unknown schema") << "/schema_version"
                                        << "2"
                                        << "schema_version is 2"
                                        << "session.json";
        QTest::newRow("no schema") << "/schema_version"
                                   << "DELETE"
                                   << "no 'schema_version'"
                                   << "session.json";
        QTest::newRow("missing node file") << "/nodes/1/data"
                                           << "\"nodes/absent.csv\""
                                           << "does not exist"
                                           << "absent.csv";
        QTest::newRow("path leaves folder") << "/nodes/0/data"
                                            << "\"../outside.csv\""
                                            << "leaves the session folder"
                                            << "session.json";
        QTest::newRow("path leaves folder deeper") << "/nodes/0/data"
                                                   << "\"nodes/../../x.csv\""
                                                   << "leaves the session folder"
                                                   << "session.json";
        QTest::newRow("absolute path") << "/nodes/0/data"
                                       << "\"/etc/passwd\""
                                       << "absolute path"
                                       << "session.json";
        QTest::newRow("duplicate ids") << "/nodes/1/id"
                                       << "1"
                                       << "node id 1 appears more than once"
                                       << "session.json";
        QTest::newRow("unknown location") << "/nodes/0/location"
                                          << "\"left_ear\""
                                          << "expected one of right_thigh"
                                          << "session.json";
        // Issue 22: two nodes at one place passed; a NUL cut the file name short.
        QTest::newRow("two nodes at one place") << "/nodes/1/location"
                                                << "\"right_thigh\""
                                                << "are both at the 'right_thigh'"
                                                << "session.json";
        QTest::newRow("NUL in a path") << "/nodes/0/data"
                                       << "\"nodes/node1.csv\\u0000.txt\""
                                       << "holds a NUL character"
                                       << "session.json";
        QTest::newRow("no nodes") << "/nodes"
                                  << "[]"
                                  << "non-empty array"
                                  << "session.json";
        QTest::newRow("missing calibration") << "/nodes/0/calibration"
                                             << "\"calibration/none.json\""
                                             << "does not exist"
                                             << "none.json";
        QTest::newRow("bad adl") << "/protocol/adl"
                                 << "11"
                                 << "protocol.adl' is 11"
                                 << "session.json";
        QTest::newRow("bad length") << "/subject/segment_lengths_cm/trunk"
                                    << "-3"
                                    << "subject.segment_lengths_cm.trunk"
                                    << "session.json";
        QTest::newRow("wrong type") << "/sampling_rate_hz"
                                    << "\"fast\""
                                    << "must be a number"
                                    << "session.json";
    }
    void rejects()
    {
        QFETCH(QString, pointer);
        QFETCH(QString, value);
        QFETCH(QString, phrase);
        QFETCH(QString, file);
        QTemporaryDir dir;
        json manifest = test::TestSessionWriter::write(path(dir), 3, 2.0);
        const json::json_pointer ptr(pointer.toStdString());
        if (value == "DELETE") {
            manifest.at(ptr.parent_pointer()).erase(ptr.back());
        } else {
            manifest[ptr] = json::parse(value.toStdString());
        }
        test::TestSessionWriter::writeManifest(path(dir), manifest);
        try {
            Session::open(path(dir));
            QFAIL("expected an error");
        } catch (const Error& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.contains(phrase), qPrintable(what));
            QVERIFY2(QString::fromStdString(e.file().filename().string()) == file,
                     qPrintable(what));
        }
    }

    void rejectsInvalidJsonWithLine()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 1, 2.0);
        std::ofstream(path(dir) / "session.json")
            << "{\n  \"schema_version\": 1,\n  \"nodes\": [,]\n}\n";
        try {
            Session::open(path(dir));
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            QCOMPARE(e.position(), std::int64_t(3));
            QVERIFY(QString::fromStdString(e.what()).contains(
                "session.json, line 3: the file is not valid JSON"));
        }
    }

    void rejectsLinkLeavingFolder()
    {
        QTemporaryDir outside;
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 1, 2.0);
        std::filesystem::rename(path(dir) / "nodes" / "node1.csv", path(outside) / "node1.csv");
        std::filesystem::create_symlink(path(outside) / "node1.csv",
                                        path(dir) / "nodes" / "node1.csv");
        try {
            Session::open(path(dir));
            QFAIL("expected a SessionError");
        } catch (const SessionError& e) {
            QVERIFY(QString::fromStdString(e.what()).contains("leads outside the session folder"));
        }
    }

    void aLinkToItselfIsNamedAsOne()
    {
        // Issue 22: it was said to lead outside the session folder.
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 1, 2.0);
        std::filesystem::remove(path(dir) / "nodes" / "node1.csv");
        std::filesystem::create_symlink("node1.csv", path(dir) / "nodes" / "node1.csv");
        try {
            Session::open(path(dir));
            QFAIL("expected a SessionError");
        } catch (const SessionError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.contains("nodes/node1.csv' cannot be followed") &&
                         what.contains("lead to itself") && !what.contains("outside"),
                     qPrintable(what));
        }
    }

    void rejectsFolderWithoutManifest()
    {
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(SessionError, Session::open(path(dir)));
        QVERIFY_THROWS_EXCEPTION(SessionError, Session::open(path(dir) / "nothing-here"));
    }

    void rejectsCalibrationWithEqualReadings()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 2, 2.0);
        json cal = json::parse(std::ifstream(path(dir) / "calibration" / "node2.json"));
        cal["accelerometer"]["minus_1g_counts"][1] = cal["accelerometer"]["plus_1g_counts"][1];
        std::ofstream(path(dir) / "calibration" / "node2.json") << cal.dump(2);
        try {
            Session::open(path(dir));
            QFAIL("expected a CalibrationError");
        } catch (const CalibrationError& e) {
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.contains("node2.json"), qPrintable(what));
            QVERIFY2(what.contains("y axis has equal +1 g and -1 g readings"), qPrintable(what));
        }
    }

    void badNodeFileNamesFileAndLine()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 2, 2.0);
        std::ofstream(path(dir) / "nodes" / "node2.csv", std::ios::app) << "1,2,3\n";
        try {
            Session::open(path(dir));
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            QCOMPARE(e.file().filename().string(), std::string("node2.csv"));
            QCOMPARE(e.position(), std::int64_t(102)); // header + 100 samples + the bad line
        }
    }

    void aFifoOrAFolderAsNodeDataIsRefusedAtOnce()
    {
        // Issue 22: a FIFO blocked every command and the workbench for ever in fopen.
        QTemporaryDir dir;
        test::TestSessionWriter::write(path(dir), 2, 2.0);
        const std::filesystem::path data = path(dir) / "nodes" / "node2.csv";
        std::filesystem::remove(data);
        QCOMPARE(::mkfifo(data.c_str(), 0644), 0);
        auto opening = std::async(std::launch::async, [&] {
            try {
                Session::open(path(dir));
                return std::string("opened");
            } catch (const FormatError& e) {
                return e.file().filename().string() + ": " + e.sentence();
            }
        });
        if (opening.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
            // Release the reader that waits for a writer, so that the test ends.
            const int fd = ::open(data.c_str(), O_WRONLY | O_NONBLOCK);
            if (fd >= 0) {
                ::close(fd);
            }
            opening.wait();
            QFAIL("opening a session whose node data is a FIFO waited for a writer");
        }
        const std::string said = opening.get();
        QVERIFY2(said.find("node2.csv: ") == 0 && said.find("FIFO") != std::string::npos,
                 said.c_str());
        std::filesystem::remove(data);
        std::filesystem::create_directory(data);
        try {
            Session::open(path(dir));
            QFAIL("a folder was read as a recording");
        } catch (const FormatError& e) {
            QVERIFY2(e.sentence().find("is a folder") != std::string::npos, e.what());
        }
    }
};

QTEST_APPLESS_MAIN(TstSession)
#include "tst_session.moc"
