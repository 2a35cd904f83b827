// Physics of the virtual nodes against independent computations of the same quantities.
#include "core/body/BodyModel.h"
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/SessionSimulator.h"
#include "core/simulate/VirtualNodeSampler.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace inertialab;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// Node frame -> earth, straight from the motion (no sampler code involved).
Eigen::Quaterniond trueNodeOrientation(const MotionSource& motion, const NodeMount& mount, double t)
{
    return motion.pose(t)[mount.segment] * mount.rotation;
}

Eigen::Vector3d mountPoint(const MotionSource& motion, const BodyModel& model,
                           const NodeMount& mount, double t)
{
    const BodyPose pose = motion.pose(t);
    // Chain of proximal joints written out here, not with BodyModel::jointPositions.
    Eigen::Vector3d p = pose.root;
    std::vector<Segment> chain;
    for (std::optional<Segment> s = mount.segment; s; s = model.parent(*s)) {
        chain.insert(chain.begin(), *s);
    }
    for (std::size_t i = 1; i < chain.size(); ++i) {
        p += pose[chain[i - 1]] * model.jointInParent(chain[i]);
    }
    return p + pose[mount.segment] * mount.point;
}

struct Setup {
    BodyModel model;
    SimulationOptions options;
    std::vector<SimulatedNode> nodes;
    std::unique_ptr<MotionSource> motion;
};

Setup noiseless(int adl, std::uint64_t seed)
{
    Setup s;
    s.options.adl = adl;
    s.options.seed = seed;
    s.options.noiseless = true;
    SessionSimulator sim(s.options);
    s.nodes = sim.plan();
    s.motion = sim.makeMotion(SessionSimulator::leadInS(s.nodes));
    sim.record(*s.motion, s.nodes);
    return s;
}

} // namespace

class TstVirtualNodes : public QObject {
    Q_OBJECT
private slots:
    void integratedGyroTracksTruth_data()
    {
        QTest::addColumn<int>("adl");
        QTest::newRow("ADL 4 walking and turning") << 4;
        QTest::newRow("ADL 9 stairs") << 9;
        QTest::newRow("ADL 10 sequence") << 10;
    }
    void integratedGyroTracksTruth()
    {
        QFETCH(int, adl);
        const Setup s = noiseless(adl, 3);
        double worstDeg = 0.0;
        for (const SimulatedNode& n : s.nodes) {
            // 60 s of motion from the start of the activity.
            const auto k0 = static_cast<std::size_t>(
                std::max(0.0, (SessionSimulator::leadInS(s.nodes) - 2.0 - n.clock.startS) * 50.0));
            const std::size_t k1 = std::min(n.ideal.size(), k0 + 3000);
            Eigen::Quaterniond q = trueNodeOrientation(*s.motion, n.mount, n.clock.timeOf(k0));
            Eigen::Vector3d previousStep = Eigen::Vector3d::Zero();
            for (std::size_t k = k0 + 1; k < k1; ++k) {
                // Each sample is the mean rate since the previous one (the counter gives dt).
                // Strapdown integration with the two-sample coning correction (Savage): the
                // mean rate alone cannot show rotation about axes that turn within 20 ms.
                const double dt = n.clock.timeOf(k) - n.clock.timeOf(k - 1);
                const Eigen::Vector3d stepVector = n.ideal[k].angularRate * dt;
                const Eigen::Vector3d rotation = stepVector + previousStep.cross(stepVector) / 12.0;
                previousStep = stepVector;
                const double angle = rotation.norm();
                if (angle > 0.0) {
                    q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle));
                }
                q.normalize();
                const double tk = n.clock.timeOf(k);
                const Eigen::Quaterniond truth = trueNodeOrientation(*s.motion, n.mount, tk);
                worstDeg = std::max(worstDeg, truth.angularDistance(q) * kRadToDeg);
            }
        }
        qInfo("ADL %d: worst orientation error after integrating the noiseless gyro: %.4f deg", adl,
              worstDeg);
        QVERIFY2(worstDeg < 0.1, qPrintable(QString::number(worstDeg)));
    }

    void accelerometerIsSpecificForce()
    {
        const Setup s = noiseless(10, 5);
        const Eigen::Vector3d g(0.0, 0.0, -VirtualNodeSampler::kGravity);
        double worst = 0.0;
        double peak = 0.0;
        for (std::size_t ni = 0; ni < s.nodes.size(); ni += 3) {
            const SimulatedNode& n = s.nodes[ni];
            for (std::size_t k = 1; k < n.ideal.size(); k += 37) {
                const double tk = n.clock.timeOf(k);
                const double window = tk - n.clock.timeOf(k - 1);
                // Mean over (t(k-1), t(k)] by Simpson's rule on a 0.25 ms grid; acceleration
                // by a five-point stencil on positions.
                constexpr int kSteps = 80;
                const double step = window / kSteps;
                const double e = 2e-4;
                Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                for (int i = 0; i <= kSteps; ++i) {
                    const double t = tk - window + i * step;
                    auto p = [&](double dtau) {
                        return mountPoint(*s.motion, s.model, n.mount, t + dtau);
                    };
                    const Eigen::Vector3d a =
                        (-p(2 * e) + 16 * p(e) - 30 * p(0) + 16 * p(-e) - p(-2 * e)) / (12 * e * e);
                    const Eigen::Vector3d f =
                        trueNodeOrientation(*s.motion, n.mount, t).conjugate() * (a - g);
                    const double weight = (i == 0 || i == kSteps) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
                    sum += weight * f;
                }
                const Eigen::Vector3d reference = sum * step / 3.0 / window;
                worst = std::max(worst, (reference - n.ideal[k].specificForce).norm());
                peak = std::max(peak, (reference - Eigen::Vector3d(0, 0, 0)).norm());
            }
        }
        qInfo("worst |f_sim - R^T(a - g)| = %.5f m/s^2 (largest |f| %.2f m/s^2)", worst, peak);
        QVERIFY(peak > 12.0); // the check covered real motion, not only standing
        QVERIFY2(worst < 0.02, qPrintable(QString::number(worst)));
    }

    void nodeAtRestReadsGravityAndBias_data()
    {
        QTest::addColumn<double>("misalignmentDeg");
        QTest::addColumn<double>("tolerance");
        // 1 count of noise is ~0.037 m/s^2 per sample, so the mean of |a| is good to ~0.005.
        QTest::newRow("orthogonal axes") << 0.0 << 0.02;
        // Non-orthogonal axes (0.5 deg sigma, default) change |a| by up to ~1 %: two-point
        // calibration cannot see cross-axis sensitivity.
        QTest::newRow("default misalignment") << 0.5 << 0.15;
    }
    void nodeAtRestReadsGravityAndBias()
    {
        QFETCH(double, misalignmentDeg);
        QFETCH(double, tolerance);
        SimulationOptions o;
        o.adl = 6;
        o.seed = 11;
        o.errors.misalignmentDeg = misalignmentDeg;
        SessionSimulator sim(o);
        std::vector<SimulatedNode> nodes = sim.plan();
        const double leadIn = SessionSimulator::leadInS(nodes);
        const auto motion = sim.makeMotion(leadIn);
        sim.record(*motion, nodes);
        for (const SimulatedNode& n : nodes) {
            // Still from the node's start until the activity begins.
            const auto still = static_cast<std::size_t>((leadIn - 0.5 - n.clock.startS) * 50.0);
            QVERIFY(still > 200);
            Eigen::Vector3d gyroMean = Eigen::Vector3d::Zero();
            double normSum = 0.0;
            for (std::size_t k = 0; k < still; ++k) {
                const AdcSample& c = n.raw.adc[k];
                Eigen::Vector3d acc;
                Eigen::Vector3d gyr;
                for (int a = 0; a < 3; ++a) {
                    acc[a] = (c[a] - n.errors.accelZero[a]) * n.errors.accelGPerCount[a] * 9.80665;
                    gyr[a] = (c[3 + a] - n.errors.gyroZero[a]) / n.errors.gyroCountsPerDegS[a] /
                             kRadToDeg;
                }
                normSum += acc.norm();
                gyroMean += gyr;
            }
            gyroMean /= static_cast<double>(still);
            const double meanNorm = normSum / static_cast<double>(still);
            QVERIFY2(std::abs(meanNorm - 9.80665) < tolerance,
                     qPrintable(QString::number(meanNorm)));
            // The gyro at rest reads its turn-on bias (+ a little walk), within noise.
            const Eigen::Vector3d bias = n.errors.gyroBiasRadS();
            const double sigma = 0.8 / 2.731 / kRadToDeg / std::sqrt(static_cast<double>(still));
            QVERIFY2((gyroMean - bias).cwiseAbs().maxCoeff() < 5 * sigma + 2e-4,
                     qPrintable(QString("node %1").arg(n.id)));
            QVERIFY(bias.norm() > 0.0);
        }
    }
};

QTEST_APPLESS_MAIN(TstVirtualNodes)
#include "tst_virtual_nodes.moc"
