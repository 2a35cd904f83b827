// The error model's statistics against the configured values.
#include "core/simulate/NodeErrorModel.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace inertialab;

namespace {

double stddev(const std::vector<double>& v)
{
    double mean = 0.0;
    for (double x : v) {
        mean += x;
    }
    mean /= static_cast<double>(v.size());
    double s = 0.0;
    for (double x : v) {
        s += (x - mean) * (x - mean);
    }
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

} // namespace

class TstErrorModel : public QObject {
    Q_OBJECT
private slots:
    void whiteNoiseMatchesConfiguration()
    {
        std::mt19937_64 rng(21);
        NodeErrorParams p;
        p.gyroBiasWalk = 0.0;
        p.accelZeroWalk = 0.0;
        p.accelNoiseCounts = 2.0;
        p.gyroNoiseCounts = 1.5;
        NodeErrorModel m = NodeErrorModel::draw(p, rng);
        IdealSample still;
        still.specificForce = Eigen::Vector3d(0, 0, 9.80665);
        std::vector<std::vector<double>> channels(6);
        for (int k = 0; k < 20000; ++k) {
            const AdcSample s = m.measure(still, 0.02, rng);
            for (int c = 0; c < 6; ++c) {
                channels[static_cast<std::size_t>(c)].push_back(s[static_cast<std::size_t>(c)]);
            }
        }
        for (int c = 0; c < 6; ++c) {
            // Rounding to whole counts adds a variance of 1/12 count^2.
            const double configured = c < 3 ? p.accelNoiseCounts : p.gyroNoiseCounts;
            const double expected = std::sqrt(configured * configured + 1.0 / 12.0);
            const double measured = stddev(channels[static_cast<std::size_t>(c)]);
            QVERIFY2(
                std::abs(measured - expected) < 0.03 * expected,
                qPrintable(QString("channel %1: %2 vs %3").arg(c).arg(measured).arg(expected)));
        }
    }

    void unitSpreadMatchesConfiguration()
    {
        std::mt19937_64 rng(5);
        const NodeErrorParams p;
        std::vector<double> accelZero;
        std::vector<double> gyroZero;
        std::vector<double> sensitivity;
        std::vector<double> turnOn;
        for (int unit = 0; unit < 2000; ++unit) {
            NodeErrorModel m = NodeErrorModel::draw(p, rng);
            accelZero.push_back(m.accelZero[0]);
            gyroZero.push_back(m.gyroZero[1]);
            sensitivity.push_back(m.accelGPerCount[2] / p.accelGPerCount - 1.0);
            turnOn.push_back(m.gyroBiasRadS().x() * 180.0 / std::numbers::pi);
        }
        // 2000 draws: a standard deviation is good to ~1.6 %; allow 6 %.
        QVERIFY(std::abs(stddev(accelZero) / p.accelZeroSigma - 1.0) < 0.06);
        QVERIFY(std::abs(stddev(gyroZero) / p.gyroZeroSigma - 1.0) < 0.06);
        QVERIFY(std::abs(stddev(sensitivity) / p.accelSensitivitySigma - 1.0) < 0.06);
        QVERIFY(std::abs(stddev(turnOn) / p.gyroTurnOnBiasDegS - 1.0) < 0.06);
    }

    void biasRandomWalkGrowsWithSqrtTime()
    {
        // After T seconds a random walk of q deg/s/sqrt(s) has spread q sqrt(T).
        const NodeErrorParams p;
        const double seconds = 3600.0;
        std::vector<double> endBias;
        for (int unit = 0; unit < 300; ++unit) {
            std::mt19937_64 rng(1000 + unit);
            NodeErrorParams q = p;
            q.gyroTurnOnBiasDegS = 0.0;
            NodeErrorModel m = NodeErrorModel::draw(q, rng);
            IdealSample still;
            for (int k = 0; k < 3600; ++k) {
                m.measure(still, seconds / 3600.0, rng);
            }
            endBias.push_back(m.gyroBiasRadS().z() * 180.0 / std::numbers::pi);
        }
        const double expected = p.gyroBiasWalk * std::sqrt(seconds);
        const double measured = stddev(endBias);
        QVERIFY2(std::abs(measured / expected - 1.0) < 0.15,
                 qPrintable(QString("%1 vs %2").arg(measured).arg(expected)));
    }

    void quantisesAndClips()
    {
        std::mt19937_64 rng(1);
        NodeErrorModel m = NodeErrorModel::ideal();
        IdealSample huge;
        huge.specificForce = Eigen::Vector3d(200.0, -200.0, 9.80665);
        huge.angularRate = Eigen::Vector3d(0.0, 100.0, -100.0);
        const AdcSample s = m.measure(huge, 0.02, rng);
        QCOMPARE(s[0], std::uint16_t(4095));
        QCOMPARE(s[1], std::uint16_t(0));
        QCOMPARE(s[2], std::uint16_t(std::lround(2048 + 1.0 / 0.0038)));
        QCOMPARE(s[3], std::uint16_t(1843));
        QCOMPARE(s[4], std::uint16_t(4095));
        QCOMPARE(s[5], std::uint16_t(0));
    }
};

QTEST_APPLESS_MAIN(TstErrorModel)
#include "tst_error_model.moc"
