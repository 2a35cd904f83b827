#include "core/Error.h"
#include "core/analysis/DriftAnalysis.h"
#include "tests/support/SyntheticRecording.h"

#include <QtTest>

#include <cmath>

using namespace inertialab;

class TstDrift : public QObject {
    Q_OBJECT
private slots:
    void measuresKnownDrift()
    {
        // 2 h still, with a known linear drift per channel (counts per hour) and 1-count noise.
        const std::array<double, 6> level = {2060.4752, 2048.0, 2311.0, 1836.2929, 1843.0, 1850.0};
        const std::array<double, 6> slope = {0.6545, 0.0, -2.0, 0.2431, 1.5, -0.8};
        test::SyntheticRecording rec(50.0, 5, 40000);
        rec.hold(level, 7200.0, 1.0, slope);
        const DriftReport r = DriftReport::analyse(rec.stream(), NodeCalibration::factory(), 50.0,
                                                   DriftParams{60.0}, "night.csv");
        QCOMPARE(r.samples, std::size_t(360000));
        QVERIFY(std::abs(r.durationS - 7199.98) < 0.01);
        for (std::size_t c = 0; c < 6; ++c) {
            const ChannelDrift& d = r.channels[c];
            // Window means sit half a window from the ends: begin at 30 s, end at 7170 s.
            const double expectedBegin = level[c] + slope[c] * (30.0 - 0.01) / 3600.0;
            const double expectedEnd = level[c] + slope[c] * (7170.0 - 0.01) / 3600.0;
            // 3000 samples of 1-count noise plus rounding: the mean is good to ~0.05 counts.
            QVERIFY2(std::abs(d.beginMeanCounts - expectedBegin) < 0.06,
                     qPrintable(QString::number(c)));
            QVERIFY(std::abs(d.endMeanCounts - expectedEnd) < 0.06);
            QCOMPARE(d.rawError, d.beginMeanCounts - d.endMeanCounts);
            QVERIFY2(std::abs(d.slopeCountsPerHour - slope[c]) < 0.01,
                     qPrintable(QString("channel %1 slope %2").arg(c).arg(d.slopeCountsPerHour)));
            QCOMPARE(d.physicalError, d.rawError * d.sensitivity);
        }
        QVERIFY(std::abs(r.channels[0].sensitivity - 0.0038) < 1e-12);
        QVERIFY(std::abs(r.channels[3].sensitivity - 1.0 / 2.731) < 1e-12);
    }

    void rejectsShortRecording()
    {
        test::SyntheticRecording rec(50.0, 6);
        rec.hold({2048, 2048, 2048, 1843, 1843, 1843}, 100.0, 1.0);
        try {
            DriftReport::analyse(rec.stream(), NodeCalibration::factory(), 50.0, DriftParams{60.0},
                                 "short.csv");
            QFAIL("expected a CalibrationError");
        } catch (const CalibrationError& e) {
            QVERIFY(QString::fromStdString(e.what()).contains("needs at least 6000"));
        }
    }
};

QTEST_APPLESS_MAIN(TstDrift)
#include "tst_drift.moc"
