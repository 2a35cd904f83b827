#include "core/Error.h"
#include "core/io/ReaderRegistry.h"
#include "core/io/ShimmerCsvReader.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace inertialab;

namespace {
const std::string kHeader = "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z\n";
}

class TstShimmerCsvReader : public QObject {
    Q_OBJECT
private slots:
    void parsesValues()
    {
        const RawStream s = ShimmerCsvReader::parse(
            kHeader + "65535,2048,0,4095,1843,1844,1845\n0,1,2,3,4,5,6\n", "node.csv");
        QCOMPARE(s.size(), std::size_t(2));
        QCOMPARE(s.counter[0], std::uint16_t(65535));
        QCOMPARE(s.counter[1], std::uint16_t(0));
        QCOMPARE(s.adc[0][0], std::uint16_t(2048));
        QCOMPARE(s.adc[0][2], std::uint16_t(4095));
        QCOMPARE(s.adc[1][5], std::uint16_t(6));
    }

    void acceptsCrlfAndMissingFinalNewline()
    {
        const RawStream crlf = ShimmerCsvReader::parse(
            "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z\r\n1,2,3,4,5,6,7\r\n"
            "656,2,3,4,5,6,8\r\n",
            "crlf.csv");
        QCOMPARE(crlf.size(), std::size_t(2));
        QCOMPARE(crlf.adc[1][5], std::uint16_t(8));
        const RawStream noFinal = ShimmerCsvReader::parse(kHeader + "1,2,3,4,5,6,7", "n.csv");
        QCOMPARE(noFinal.size(), std::size_t(1));
        QCOMPARE(noFinal.adc[0][5], std::uint16_t(7));
    }

    void acceptsUtf8ByteOrderMark()
    {
        const RawStream s =
            ShimmerCsvReader::parse("\xEF\xBB\xBF" + kHeader + "1,2,3,4,5,6,7\n", "n.csv");
        QCOMPARE(s.size(), std::size_t(1));
    }

    void acceptsHeaderCaseAndSpaces()
    {
        const RawStream s = ShimmerCsvReader::parse(
            "Timestamp,Accel_X,Accel_Y,Accel_Z,Gyro_X,Gyro_Y,Gyro_Z \n 1, 2,3,4,5,6,7\n", "n.csv");
        QCOMPARE(s.adc[0][0], std::uint16_t(2));
        // Issue 22: spaces around each name were refused, though the docs say they are ignored.
        const RawStream spaced = ShimmerCsvReader::parse(
            " timestamp , accel_x ,accel_y, accel_z\t, gyro_x , gyro_y , gyro_z\n1,2,3,4,5,6,7\n",
            "n.csv");
        QCOMPARE(spaced.adc[0][0], std::uint16_t(2));
        QCOMPARE(ShimmerCsvReader().score("n.txt", " timestamp , accel_x ,accel_y\n"), 100);
    }

    void aLastLineCutOffMidWriteIsLeftOut_data()
    {
        QTest::addColumn<QString>("tail");
        QTest::addColumn<int>("samples");
        QTest::addColumn<int>("cutOff");
        QTest::addColumn<QString>("error");
        QTest::newRow("three of seven values") << "656,2,3" << 1 << 3 << "";
        QTest::newRow("cut after a comma") << "656,2,3,4,5,6," << 1 << 3 << "";
        QTest::newRow("one digit") << "6" << 1 << 3 << "";
        // Whole but without its line ending: a sample like any other.
        QTest::newRow("complete, no newline") << "656,2,3,4,5,6,7" << 2 << 0 << "";
        // With its line ending the logger finished the line: short is damage.
        QTest::newRow("short, with a newline") << "656,2,3\n" << 0 << 0 << "but found 3";
        QTest::newRow("damage in a whole line") << "656,2,x,4,5,6,7\n" << 0 << 0 << "accel_y";
    }

    void aLastLineCutOffMidWriteIsLeftOut()
    {
        // Issue 21: a battery that dies mid-write is the normal end of a field recording.
        QFETCH(QString, tail);
        QFETCH(int, samples);
        QFETCH(int, cutOff);
        QFETCH(QString, error);
        const std::string text =
            ShimmerCsvReader::header() + "\n1,2,3,4,5,6,7\n" + tail.toStdString();
        std::int64_t cutOffLine = -1;
        try {
            const RawStream s = ShimmerCsvReader::parse(text, "node.csv", &cutOffLine);
            QVERIFY2(error.isEmpty(), "expected a FormatError");
            QCOMPARE(s.size(), std::size_t(samples));
            QCOMPARE(cutOffLine, std::int64_t(cutOff == 0 ? -1 : cutOff));
        } catch (const FormatError& e) {
            QVERIFY2(!error.isEmpty(), e.what());
            QVERIFY2(QString(e.what()).contains(error), e.what());
        }
    }

    void rejects_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("phrase");
        const QString h = QString::fromStdString(kHeader);
        QTest::newRow("empty file") << "" << 1 << "the file is empty";
        QTest::newRow("header only") << h << 1 << "header line but no samples";
        QTest::newRow("missing header column")
            << "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y\n1,2,3,4,5,6\n"
            << 1 << "expected the header";
        QTest::newRow("extra header column")
            << "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z,mag_x\n"
            << 1 << "(8 columns)";
        QTest::newRow("missing column") << h + "1,2,3,4,5,6,7\n2,3,4,5,6,7\n"
                                        << 3
                                        << "expected 7 comma-separated values (timestamp, accel "
                                           "x/y/z, gyro x/y/z) but found 6";
        QTest::newRow("extra column") << h + "1,2,3,4,5,6,7,8\n" << 2 << "but found 8";
        QTest::newRow("trailing comma") << h + "1,2,3,4,5,6,7,\n" << 2 << "but found 8";
        QTest::newRow("non-numeric") << h + "1,2,3,4,5,6,7\n2,3,x4,5,6,7,8\n"
                                     << 3 << "the accel_y value 'x4' is not a whole number";
        QTest::newRow("decimal") << h + "1,2,3,4,5.5,6,7\n" << 2 << "gyro_x value '5.5'";
        QTest::newRow("negative") << h + "1,2,3,-4,5,6,7\n" << 2 << "accel_z value '-4'";
        QTest::newRow("empty cell") << h + "1,2,,4,5,6,7\n" << 2 << "accel_y value ''";
        QTest::newRow("adc above 4095")
            << h + "1,2,3,4,4096,6,7\n"
            << 2 << "gyro_x value 4096 is outside the 12-bit ADC range 0..4095";
        QTest::newRow("counter above 65535") << h + "65536,2,3,4,5,6,7\n"
                                             << 2 << "16-bit counter range";
        // Parsed without asking for cut-off lines (aLastLineCutOffMidWriteIsLeftOut):
        QTest::newRow("truncated last line")
            << h + "1,2,3,4,5,6,7\n656,2,3" << 3 << "The last line is incomplete";
        QTest::newRow("short line before the end")
            << h + "1,2,3,4,5,6,7\n656,2,3\n657,2,3,4,5,6,7\n"
            << 3 << "but found 3";
        QTest::newRow("crlf bad cell")
            << "timestamp,accel_x,accel_y,accel_z,gyro_x,gyro_y,gyro_z\r\n"
               "1,2,3,4,5,6,7\r\n1,2,3,4,5,6,abc\r\n"
            << 3 << "gyro_z value 'abc'";
    }
    void rejects()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, phrase);
        try {
            ShimmerCsvReader::parse(text.toStdString(), "session/nodes/n1.csv");
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            QCOMPARE(e.position(), std::int64_t(line));
            QCOMPARE(e.where(), Error::Where::Line);
            const QString what = QString::fromStdString(e.what());
            QVERIFY2(what.startsWith("session/nodes/n1.csv, line " + QString::number(line) + ": "),
                     qPrintable(what));
            QVERIFY2(what.contains(phrase), qPrintable(what));
        }
    }

    void registryPicksReaderAndNamesMissingFile()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("n.csv").toStdString();
        std::ofstream(file) << kHeader << "1,2,3,4,5,6,7\n";
        const RecordingReader* reader = ReaderRegistry::instance().find(file);
        QVERIFY(reader != nullptr);
        QCOMPARE(QString::fromStdString(reader->name()), QString("SHIMMER CSV"));
        const NodeRecording r = ReaderRegistry::instance().read(file);
        QVERIFY(r.raw.has_value());
        QCOMPARE(r.size(), std::size_t(1));

        const std::filesystem::path missing = dir.filePath("absent.csv").toStdString();
        try {
            ReaderRegistry::instance().read(missing);
            QFAIL("expected a FormatError");
        } catch (const FormatError& e) {
            QVERIFY(QString::fromStdString(e.what()).contains("absent.csv"));
        }
        const std::filesystem::path unknown = dir.filePath("notes.bin").toStdString();
        std::ofstream(unknown) << "hello";
        QVERIFY_THROWS_EXCEPTION(FormatError, ReaderRegistry::instance().read(unknown));
    }
};

QTEST_APPLESS_MAIN(TstShimmerCsvReader)
#include "tst_shimmer_csv_reader.moc"
