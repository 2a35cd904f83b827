// Eq 6.1 motion starts and zero-error compensation (thesis 6.1.1, 6.1.3) against known truth.
#include "core/Error.h"
#include "core/sync/MotionOnsetDetector.h"
#include "core/sync/SyncReport.h"
#include "core/sync/ZeroErrorCompensation.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace inertialab;

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// A gyro stream: still with a constant bias and white noise, then a minimum-jerk rotation of
/// `degrees` about x over `moveS`, then still again. Rates in rad/s.
CalibratedStream stillMoveStill(double stillS, double moveS, double degrees, double afterS,
                                const Eigen::Vector3d& biasDegS, double noiseDegS, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseDegS);
    CalibratedStream s;
    const double total = stillS + moveS + afterS;
    for (int k = 0; k < static_cast<int>(total * 50); ++k) {
        const double t = k / 50.0;
        double rate = 0.0;
        if (t > stillS && t < stillS + moveS) {
            const double u = (t - stillS) / moveS;
            rate = degrees / moveS * 30.0 * u * u * (1 - u) * (1 - u); // minimum-jerk speed
        }
        s.time.push_back(k * 20'000'000LL);
        s.acc.emplace_back(0, 0, 9.81);
        Eigen::Vector3d w(rate, 0, 0);
        w += biasDegS;
        for (int a = 0; a < 3; ++a) {
            w[a] += noise(rng);
        }
        s.gyr.push_back(w / kDegPerRad);
    }
    return s;
}

} // namespace

class TstSynchronizer : public QObject {
    Q_OBJECT
private slots:
    void motionStartTimeCountsBridgedSlots()
    {
        // Node started 30 samples after the first; it moved at its file's sample 200, after
        // a run of 3 dropped samples at 120 and 2 more at 250 (after the onset, not counted).
        SyncReport report;
        report.rateHz = 50.0;
        report.commonBeginSample = 40;
        NodeSyncReport n;
        n.delaySamples = 30;
        n.motionStartSample = 200;
        n.gaps = {{120, 3, 80'000'000}, {250, 2, 60'000'000}};
        report.nodes = {n};
        QCOMPARE(report.motionStartTime(report.nodes[0]), TimeNs{30 + 200 + 3} * 20'000'000);
        QCOMPARE(report.commonBeginTime(), TimeNs{40} * 20'000'000);
    }
    void onsetRejectsNoisePeaks()
    {
        CalibratedStream s;
        for (int k = 0; k < 400; ++k) {
            double rate = 0.0;
            if (k == 50 || k == 51) {
                rate = 30.0; // a two-sample knock: above H1, but the windows stay quiet
            }
            if (k >= 200) {
                rate = std::min(60.0, (k - 199) * 3.0); // real motion ramps up and stays
            }
            s.time.push_back(k * 20'000'000LL);
            s.acc.emplace_back(0, 0, 9.81);
            s.gyr.emplace_back(rate / kDegPerRad, 0, 0);
        }
        const auto onset = MotionOnsetDetector().find(s);
        QVERIFY(onset.has_value());
        QCOMPARE(onset->sample, std::size_t(202)); // first sample above 8 deg/s
        QCOMPARE(onset->rejectedPeaks, std::size_t(2));
        QVERIFY(!MotionOnsetDetector().find(s, 203).has_value() ||
                MotionOnsetDetector().find(s, 203)->sample == 203);
    }

    void stillNodeHasNoOnset()
    {
        const CalibratedStream s = stillMoveStill(30.0, 1.0, 0.0, 5.0, {0.2, -0.1, 0.25}, 0.3, 4);
        QVERIFY(!MotionOnsetDetector().find(s).has_value());
    }

    void onsetMatchesTruthUnderNoise_data()
    {
        QTest::addColumn<double>("moveS");
        QTest::addColumn<double>("degrees");
        QTest::newRow("slow reach, 1.3 s, 90 deg") << 1.3 << 90.0;
        QTest::newRow("stand up, 2.3 s, 90 deg") << 2.3 << 90.0;
        QTest::newRow("small sway, 1.5 s, 15 deg") << 1.5 << 15.0;
    }
    void onsetMatchesTruthUnderNoise()
    {
        QFETCH(double, moveS);
        QFETCH(double, degrees);
        int within2 = 0;
        for (unsigned seed = 1; seed <= 50; ++seed) {
            const CalibratedStream s =
                stillMoveStill(12.0, moveS, degrees, 6.0, {0.0, 0.0, 0.0}, 0.29, seed);
            // Truth: the first sample whose noiseless rate passes H1 = 8 deg/s.
            std::size_t truth = 0;
            for (std::size_t k = 0; k < s.size(); ++k) {
                const double u = (k / 50.0 - 12.0) / moveS;
                const double rate =
                    (u > 0 && u < 1) ? degrees / moveS * 30 * u * u * (1 - u) * (1 - u) : 0.0;
                if (rate > 8.0) {
                    truth = k;
                    break;
                }
            }
            const auto onset = MotionOnsetDetector().find(s);
            QVERIFY(onset.has_value());
            within2 += std::llabs(static_cast<long long>(onset->sample) -
                                  static_cast<long long>(truth)) <= 2
                           ? 1
                           : 0;
        }
        QVERIFY2(within2 >= 49, qPrintable(QString::number(within2)));
    }

    void zeroErrorRemovesTheBias()
    {
        const Eigen::Vector3d bias(0.23, -0.08, 0.17); // deg/s, Table 6.1's range
        double worst = 0.0;
        for (unsigned seed = 1; seed <= 20; ++seed) {
            const CalibratedStream s = stillMoveStill(15.0, 1.5, 60.0, 8.0, bias, 0.29, seed);
            const auto onset = MotionOnsetDetector().find(s);
            QVERIFY(onset.has_value());
            const ZeroErrorReport r = ZeroErrorReport::measure(s, onset->sample, 50.0);
            // The protocol window ends half a second before the motion and reaches back over
            // all the stillness before it (15 s here).
            QCOMPARE(r.windowEnd, onset->sample - 25);
            QVERIFY(r.windowEnd - r.windowBegin >= 600);
            // What remains after compensation is the offset's error: noise / sqrt(N), about
            // 0.011 deg/s per axis here.
            worst = std::max(worst, ((r.offset * kDegPerRad) - bias).cwiseAbs().maxCoeff());
            QVERIFY(((r.before * kDegPerRad) - bias).cwiseAbs().maxCoeff() < 0.05);
            // Table 6.1's "after", measured on the other still stretch, reads near zero (to its
            // own noise, ~0.02 deg/s).
            QVERIFY(r.checkBegin > onset->sample);
            QVERIFY((r.after * kDegPerRad).cwiseAbs().maxCoeff() < 0.1);
            const CalibratedStream c = r.apply(s);
            QVERIFY((c.gyr[10] - (s.gyr[10] - r.offset)).norm() < 1e-15);
        }
        qInfo("worst residual zero error after compensation: %.4f deg/s", worst);
        QVERIFY2(worst < 0.05, qPrintable(QString::number(worst)));
    }

    void noStillnessBeforeMotionIsAnError()
    {
        const CalibratedStream s = stillMoveStill(0.5, 2.0, 90.0, 5.0, {0.1, 0.1, 0.1}, 0.3, 9);
        QVERIFY_THROWS_EXCEPTION(Error, ZeroErrorReport::measure(s, 26, 50.0));
    }
};

QTEST_APPLESS_MAIN(TstSynchronizer)
#include "tst_synchronizer.moc"
