#include "core/Error.h"
#include "core/io/ConsensysReader.h"
#include "core/io/ReaderRegistry.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

using namespace inertialab;

namespace {

std::string header(const std::string& gyroUnit = "deg/s")
{
    const std::string n = "Shimmer_5E2A";
    return "\"sep=\t\"\n" + n + "_Timestamp_Unix_CAL\t" + n + "_Accel_LN_X_CAL\t" + n +
           "_Accel_LN_Y_CAL\t" + n + "_Accel_LN_Z_CAL\t" + n + "_Gyro_X_CAL\t" + n +
           "_Gyro_Y_CAL\t" + n + "_Gyro_Z_CAL\t" + n + "_Mag_X_CAL\t\n" +
           "ms\tm/(s^2)\tm/(s^2)\tm/(s^2)\t" + gyroUnit + "\t" + gyroUnit + "\t" + gyroUnit +
           "\tlocal_flux*\t\n";
}

} // namespace

class TstConsensysReader : public QObject {
    Q_OBJECT
private slots:
    void parsesPhysicalUnits()
    {
        const std::string text = header() +
                                 "1600000000000.000\t0.1\t-0.2\t9.81\t180\t-90\t0\t0.5\t\n"
                                 "1600000000019.531\t0.1\t-0.2\t9.81\t0\t0\t57.2957795\t0.5\t\r\n"
                                 "1600000000039.062\t0.1\t-0.2\t9.81\t0\t0\t0\t0.5\n";
        const NodeRecording r = ConsensysReader::parse(text, "export.csv");
        QVERIFY(r.physical.has_value());
        QVERIFY(!r.raw.has_value());
        const CalibratedStream& s = *r.physical;
        QCOMPARE(s.size(), std::size_t(3));
        QCOMPARE(s.time[0], TimeNs(0));
        QCOMPARE(s.time[1], TimeNs(19'531'000));
        QCOMPARE(r.clockStartNs, std::int64_t(1'600'000'000'000'000'000));
        QVERIFY(std::abs(s.gyr[0].x() - M_PI) < 1e-12);
        QVERIFY(std::abs(s.gyr[0].y() + M_PI / 2) < 1e-12);
        QVERIFY(std::abs(s.gyr[1].z() - 1.0) < 1e-8);
        QCOMPARE(s.acc[2].z(), 9.81);
        QVERIFY(std::abs(r.nominalRateHz - 51.2) < 0.01);
    }

    void aLastRowCutOffMidWriteIsLeftOut()
    {
        const std::string whole = header() +
                                  "1600000000000.000\t0.1\t-0.2\t9.81\t180\t-90\t0\t0.5\t\n"
                                  "1600000000019.531\t0.1\t-0.2\t9.81\t0\t0\t0\t0.5\t\n";
        const NodeRecording r =
            ConsensysReader::parse(whole + "1600000000039.062\t0.1\t-0.", "export.csv");
        QCOMPARE(r.physical->size(), std::size_t(2));
        QCOMPARE(r.cutOffLine, std::int64_t(6));
        QCOMPARE(ConsensysReader::parse(whole, "export.csv").cutOffLine, std::int64_t(0));
        // A short row the export finished (it has its line ending) is damage.
        QVERIFY_THROWS_EXCEPTION(
            FormatError, ConsensysReader::parse(whole + "1600000000039.062\t0.1\n", "export.csv"));
    }

    void registryRecognisesExport()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("export.csv").toStdString();
        std::ofstream(file, std::ios::binary) << header() << "1000\t0\t0\t9.8\t0\t0\t0\t0\n";
        QCOMPARE(QString::fromStdString(ReaderRegistry::instance().find(file)->name()),
                 QString("Shimmer Consensys export"));
    }

    void rejects_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("phrase");
        const QString h = QString::fromStdString(header());
        QTest::newRow("no sep line") << "a\tb\n" << 1 << "sep=<tab>";
        QTest::newRow("missing gyro column") << "\"sep=\t\"\nS_Timestamp_Unix_CAL\tS_Accel_LN_X_"
                                                "CAL\tS_Accel_LN_Y_CAL\tS_Accel_LN_Z_CAL\n"
                                             << 2 << "_Gyro_X_CAL";
        QTest::newRow("wrong unit")
            << QString::fromStdString(header("rad/s")) << 3 << "expected 'deg/s'";
        QTest::newRow("header only") << h << 3 << "no samples";
        QTest::newRow("non-numeric") << h + "1000\t0\tabc\t9.8\t0\t0\t0\t0\n"
                                     << 4 << "Accel_LN_Y_CAL value 'abc' is not a number";
        QTest::newRow("missing column") << h + "1000\t0\t0\t9.8\t0\n"
                                        << 4 << "tab-separated values but found 5";
        QTest::newRow("time goes back")
            << h + "1000\t0\t0\t9.8\t0\t0\t0\t0\n999\t0\t0\t9.8\t0\t0\t0\t0\n"
            << 5 << "does not increase";
    }
    void rejects()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, phrase);
        try {
            ConsensysReader::parse(text.toStdString(), "export.csv");
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            QCOMPARE(e.position(), std::int64_t(line));
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.startsWith("export.csv, line "), qPrintable(what));
            QVERIFY2(what.contains(phrase), qPrintable(what));
        }
    }
};

QTEST_APPLESS_MAIN(TstConsensysReader)
#include "tst_consensys_reader.moc"
