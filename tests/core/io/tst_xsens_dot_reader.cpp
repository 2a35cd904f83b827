// Movella DOT CSV exports (issue 23): read back sample for sample, SampleTimeFine unwrapped
// across its 32-bit wrap and kept as the synced set's clock, a file without the sensor's own
// acceleration refused in a sentence.
#include "core/Error.h"
#include "core/io/BodyLocationLabel.h"
#include "core/io/ReaderRegistry.h"
#include "core/io/XsensDotReader.h"
#include "tests/support/DotCsvWriter.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

using namespace inertialab;

namespace {

CalibratedStream stream(double rateHz, int samples)
{
    CalibratedStream s;
    for (int i = 0; i < samples; ++i) {
        s.time.push_back(std::llround(i * 1e6 / rateHz) * 1000); // whole us, as DOT stamps
        s.acc.emplace_back(0.3 * std::sin(0.05 * i), -0.2, 9.81);
        s.gyr.emplace_back(0.5 * std::cos(0.03 * i), 0.01, -0.2);
    }
    return s;
}

std::string errorOf(std::string_view text, const char* name)
{
    try {
        XsensDotReader::parse(text, name);
    } catch (const FormatError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

class TstXsensDotReader : public QObject {
    Q_OBJECT
private slots:
    void whatIsWrittenIsReadBackAcrossTheWrap()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("D422CD0012_20240301.csv").toStdString();
        const CalibratedStream written = stream(60.0, 1200); // 20 s at DOT's 60 Hz
        // SampleTimeFine starts 5 s before its 2^32 us wrap.
        std::ofstream(file) << test::dotCsv(written, "LeftFoot",
                                            (std::uint64_t{1} << 32) - 5'000'000);
        QCOMPARE(ReaderRegistry::instance().find(file)->name(), std::string("Movella DOT CSV"));
        const NodeRecording r = ReaderRegistry::instance().read(file);
        QCOMPARE(r.label, std::string("LeftFoot"));
        QCOMPARE(bodyLocationFromLabel(r.label), std::optional(BodyLocation::LeftFoot));
        // SampleTimeFine is the synced set's clock, which wraps at 2^32 us.
        QCOMPARE(r.clockStartNs, (std::int64_t{1} << 32) * 1000 - 5'000'000'000);
        QCOMPARE(r.clockWrapNs, (std::int64_t{1} << 32) * 1000);
        QVERIFY(std::abs(r.nominalRateHz - 60.0) < 0.01);
        QCOMPARE(r.size(), written.size());
        double worst = 0.0;
        for (std::size_t i = 0; i < r.size(); ++i) {
            QCOMPARE(r.physical->time[i], written.time[i]);
            worst = std::max({worst, (r.physical->acc[i] - written.acc[i]).norm(),
                              (r.physical->gyr[i] - written.gyr[i]).norm()});
        }
        QVERIFY2(worst < 1e-7, qPrintable(QString::number(worst)));
    }

    void withoutADeviceTagTheFileNameIsTheLabel()
    {
        std::string text = test::dotCsv(stream(120.0, 10), "", 1000);
        text = text.substr(text.find('\n') + 1); // no DeviceTag line
        const NodeRecording r = XsensDotReader::parse(text, "/data/right_thigh_D4.csv");
        QCOMPARE(r.label, std::string("right_thigh_D4"));
        QCOMPARE(bodyLocationFromLabel(r.label), std::optional(BodyLocation::RightThigh));
    }

    void whatCannotBeUsedIsASentence()
    {
        const std::string freeAcc =
            "DeviceTag: 3\nPacketCounter,SampleTimeFine,Euler_X,Euler_Y,"
            "Euler_Z,FreeAcc_X,FreeAcc_Y,FreeAcc_Z,Status\n1,100,0,0,0,0,0,0,0\n";
        std::string e = errorOf(freeAcc, "fusion.csv");
        QVERIFY2(e.find("fusion.csv") != std::string::npos &&
                     e.find("FreeAcc (acceleration with gravity removed") != std::string::npos &&
                     e.find("line 2") != std::string::npos,
                 e.c_str());
        const std::string noGyr = "PacketCounter,SampleTimeFine,Acc_X,Acc_Y,Acc_Z\n1,100,0,0,9.8\n";
        e = errorOf(noGyr, "acc.csv");
        QVERIFY2(e.find("no Gyr_X, Gyr_Y, Gyr_Z") != std::string::npos, e.c_str());
        // A value that is not a number: the line and the column.
        std::string text = test::dotCsv(stream(60.0, 5), "3", 0);
        text.replace(text.rfind("9.81"), 4, "x.81");
        e = errorOf(text, "bad.csv");
        QVERIFY2(e.find("bad.csv, line 11") != std::string::npos &&
                     e.find("'Acc_Z' value 'x.81' is not a number") != std::string::npos,
                 e.c_str());
        // The counter falling back by less than half a wrap is not a wrap: time going back.
        text = test::dotCsv(stream(60.0, 5), "3", 10'000'000);
        text.replace(text.rfind(",10066667,"), 10, ",10000000,");
        e = errorOf(text, "back.csv");
        QVERIFY2(e.find("the time does not increase") != std::string::npos, e.c_str());
        e = errorOf("just,some,text\n1,2,3\n", "other.csv");
        QVERIFY2(e.find("not a Movella DOT export") != std::string::npos, e.c_str());
    }

    void aLastLineCutOffIsLeftOut()
    {
        std::string text = test::dotCsv(stream(60.0, 50), "3", 0);
        text.resize(text.size() - 20); // the battery died mid-row
        const NodeRecording r = XsensDotReader::parse(text, "cut.csv");
        QCOMPARE(r.size(), std::size_t(49));
        QVERIFY(r.cutOffLine > 0);
    }
};

QTEST_GUILESS_MAIN(TstXsensDotReader)
#include "tst_xsens_dot_reader.moc"
