// Eq 6.1 motion starts and zero-error compensation (thesis 6.1.1, 6.1.3) against known truth.
#include "core/Error.h"
#include "core/sync/MotionOnsetDetector.h"
#include "core/sync/RateConverter.h"
#include "core/sync/SyncReport.h"
#include "core/sync/ZeroErrorCompensation.h"

#include <QtTest>

#include <Eigen/Geometry>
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
    void aNodeAtAnotherRateIsBroughtToTheSessions()
    {
        // 128 Hz to 50 Hz: a 2 Hz movement survives, a 40 Hz vibration (above the new
        // Nyquist frequency, 25 Hz) does not alias into it, and a dropped run stays a gap.
        CalibratedStream in;
        for (int i = 0; i < 1280; ++i) {
            if (i >= 600 && i < 610) {
                continue; // ten samples lost
            }
            const double t = i / 128.0;
            in.time.push_back(std::llround(t * 1e9));
            const double slow = std::sin(2 * std::numbers::pi * 2.0 * t);
            const double fast = 0.5 * std::sin(2 * std::numbers::pi * 40.0 * t);
            in.gyr.emplace_back(slow + fast, slow, 0.0);
            in.acc.emplace_back(0.0, 0.0, 9.81);
        }
        const CalibratedStream out = RateConverter::convert(in, 128.0, 50.0);
        double worst = 0.0;
        std::size_t inGap = 0;
        for (std::size_t k = 0; k < out.size(); ++k) {
            const double t = static_cast<double>(out.time[k]) / 1e9;
            QCOMPARE(out.time[k] % 20'000'000, std::int64_t(0)); // on the 50 Hz grid
            inGap += t > 599.0 / 128 && t < 610.0 / 128 ? 1 : 0;
            if (t > 0.5 && t < 9.5) { // away from the filter's ends
                const double slow = std::sin(2 * std::numbers::pi * 2.0 * t);
                worst = std::max(worst, std::abs(out.gyr[k].x() - slow));
            }
        }
        QCOMPARE(inGap, std::size_t(0));
        QVERIFY(out.size() > 480 && out.size() < 500);
        QVERIFY2(worst < 0.08, qPrintable(QString::number(worst))); // of a 0.5 vibration
        // Up: 50 to 128 Hz interpolates.
        const CalibratedStream up = RateConverter::convert(out, 50.0, 128.0);
        QVERIFY(std::abs(static_cast<double>(up.size()) - 128.0 / 50.0 * out.size()) < 40);
    }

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

    void noQuietBeforeMotionUsesTheQuietAfter()
    {
        // Half a second of quiet before the motion (a trial started mid-standing): the zero
        // error comes from the 5 s after it, with a note, instead of refusing the node.
        const Eigen::Vector3d bias(0.1, -0.2, 0.15);
        const CalibratedStream s = stillMoveStill(0.5, 2.0, 90.0, 6.0, bias, 0.3, 9);
        const ZeroErrorReport r = ZeroErrorReport::measure(s, 26, 50.0);
        QVERIFY(r.measured);
        QVERIFY(r.windowBegin >= 26);
        QVERIFY2(r.note.find("after") != std::string::npos, r.note.c_str());
        QVERIFY(((r.offset * kDegPerRad) - bias).cwiseAbs().maxCoeff() < 0.05);
        QVERIFY(r.uncertaintyDegS > 0.0 && r.uncertaintyDegS < 0.05);
    }

    void aNodeThatIsNeverQuietIsAWarningNotAnError()
    {
        // Turning back and forth at up to 60 deg/s the whole time: nothing to measure on.
        CalibratedStream s;
        for (int k = 0; k < 1000; ++k) {
            const double t = k / 50.0;
            s.time.push_back(k * 20'000'000LL);
            s.acc.emplace_back(0, 0, 9.81);
            s.gyr.emplace_back(
                Eigen::Vector3d(60.0 * std::sin(2.0 * std::numbers::pi * 0.7 * t), 1.0, -1.0) /
                kDegPerRad);
        }
        const ZeroErrorReport r = ZeroErrorReport::measure(s, 0, 50.0);
        QVERIFY(!r.measured);
        QVERIFY2(r.note.find("cannot be measured") != std::string::npos, r.note.c_str());
        QVERIFY(r.uncertaintyDegS > 1.0); // honest: the median of a moving node is a guess
        QVERIFY(((r.offset * kDegPerRad) - Eigen::Vector3d(0, 1, -1)).cwiseAbs().maxCoeff() <
                    1e-9 ||
                std::abs(r.offset.x() * kDegPerRad) < 60.0);
    }

    void swayIsNotTakenForZeroError_data()
    {
        QTest::addColumn<double>("quietS");
        QTest::newRow("protocol, 10 s") << 10.0;
        QTest::newRow("short trial, 3 s") << 3.0;
    }
    void swayIsNotTakenForZeroError()
    {
        // A person standing "still" sways like an inverted pendulum about the ankles (the
        // sternum 1.3 m up): 0.2-0.8 Hz, about 0.4 deg RMS, so the gyro reads ~1.2 deg/s RMS
        // (docs/synchronization.md). Over a few seconds the sway's own net turn is tenths of a
        // degree, which a plain mean would take for zero error; gravity in the accelerometer
        // sees the same turn and takes it back out.
        QFETCH(double, quietS);
        const double rate = 50.0;
        const double h = 1.3;
        double worstPlain = 0.0;
        double worst = 0.0;
        for (unsigned seed = 1; seed <= 30; ++seed) {
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            std::normal_distribution<double> noise(0.0, 1.0);
            const Eigen::Vector3d bias(0.8 * (unit(rng) - 0.5), 0.8 * (unit(rng) - 0.5),
                                       0.8 * (unit(rng) - 0.5)); // deg/s
            struct Wave {
                double amplitude, hz, phase;
                int axis;
            };
            std::vector<Wave> waves;
            for (int axis = 0; axis < 2; ++axis) {
                for (int k = 0; k < 4; ++k) {
                    waves.push_back({(axis == 0 ? 0.3 : 0.2) * std::numbers::pi / 180.0,
                                     0.2 + 0.6 * unit(rng), 2 * std::numbers::pi * unit(rng),
                                     axis});
                }
            }
            CalibratedStream s;
            const auto n = static_cast<int>(quietS * rate);
            for (int k = 0; k < n; ++k) {
                const double t = k / rate;
                Eigen::Vector2d angle = Eigen::Vector2d::Zero();
                Eigen::Vector2d speed = Eigen::Vector2d::Zero();
                Eigen::Vector2d accel = Eigen::Vector2d::Zero();
                for (const Wave& w : waves) {
                    const double om = 2 * std::numbers::pi * w.hz;
                    angle[w.axis] += w.amplitude * std::sin(om * t + w.phase);
                    speed[w.axis] += w.amplitude * om * std::cos(om * t + w.phase);
                    accel[w.axis] -= w.amplitude * om * om * std::sin(om * t + w.phase);
                }
                // Small angles about x (roll) and y (pitch): the node's axes and position.
                const Eigen::Matrix3d R = (Eigen::AngleAxisd(angle[0], Eigen::Vector3d::UnitX()) *
                                           Eigen::AngleAxisd(angle[1], Eigen::Vector3d::UnitY()))
                                              .toRotationMatrix();
                // p = h R e_z; its acceleration to first order in the angles.
                const Eigen::Vector3d a(h * accel[1], -h * accel[0], 0.0);
                const Eigen::Vector3d f = R.transpose() * (a + Eigen::Vector3d(0, 0, 9.81));
                s.time.push_back(static_cast<TimeNs>(k) * 20'000'000LL);
                s.acc.emplace_back(f + 0.03 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
                const Eigen::Vector3d w(speed[0], speed[1], 0.0);
                s.gyr.emplace_back(
                    w + (bias + 0.29 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng))) /
                            kDegPerRad);
            }
            const ZeroErrorReport r = ZeroErrorReport::measure(s, s.size(), rate);
            QVERIFY(r.measured);
            worst = std::max(worst, ((r.offset * kDegPerRad) - bias).cwiseAbs().maxCoeff());
            worstPlain =
                std::max(worstPlain,
                         ((ZeroErrorReport::measure(s, s.size(), rate).before * kDegPerRad) - bias)
                             .cwiseAbs()
                             .maxCoeff());
            // The uncertainty it reports covers what it missed (3 sigma).
            QVERIFY2(((r.offset * kDegPerRad) - bias).cwiseAbs().maxCoeff() <
                         3.0 * r.uncertaintyDegS + 0.01,
                     qPrintable(QString("seed %1: off by %2, uncertainty %3")
                                    .arg(seed)
                                    .arg(((r.offset * kDegPerRad) - bias).cwiseAbs().maxCoeff())
                                    .arg(r.uncertaintyDegS)));
        }
        qInfo("%.0f s of sway: worst zero error %.3f deg/s (a plain mean: %.3f)", quietS, worst,
              worstPlain);
        QVERIFY(worst < worstPlain);
        if (quietS >= 10.0) {
            QVERIFY2(worst < 0.1, qPrintable(QString::number(worst)));
        }
    }
};

QTEST_APPLESS_MAIN(TstSynchronizer)
#include "tst_synchronizer.moc"
