// Orientation estimators against known truth: analytic rotations, and BROAD's optical reference.
#include "core/Error.h"
#include "core/analysis/BroadEvaluation.h"
#include "core/analysis/OrientationError.h"
#include "core/io/BroadTrial.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/orientation/ExactIntegrator.h"
#include "core/orientation/GravityFilter.h"
#include "core/orientation/InitialAttitude.h"
#include "core/orientation/OptimalOrderEstimator.h"
#include "core/orientation/RecordingSmoother.h"
#include "core/orientation/SessionOrientation.h"
#include "core/orientation/SingleOrderEstimator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <hdf5.h>
#include <limits>
#include <numbers>
#include <random>

using namespace inertialab;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A coning motion: spin about the body x axis while that axis precesses about earth z, so the
/// body rate turns continuously and rotation orders matter.
Eigen::Quaterniond coning(double t, double spinHz, double precessionHz)
{
    const double spin = spinHz * 2 * std::numbers::pi;
    const double prec = precessionHz * 2 * std::numbers::pi;
    return Eigen::Quaterniond(Eigen::AngleAxisd(prec * t, Eigen::Vector3d::UnitZ())) *
           Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())) *
           Eigen::Quaterniond(Eigen::AngleAxisd(spin * t, Eigen::Vector3d::UnitX()));
}

/// Worst error (deg; inclination, or total) of an estimator over `seconds` of coning sampled
/// at `rateHz`, fed the mean body rate over each period and a gravity-only accelerometer.
double worstOnConing(OrientationEstimator& e, double rateHz, double seconds, double spinHz,
                     bool inclination = false)
{
    const double dt = 1.0 / rateHz;
    e.reset(coning(0, spinHz, 0.5));
    double worst = 0;
    for (int k = 0; k < static_cast<int>(seconds * rateHz); ++k) {
        const double t = k * dt;
        const Eigen::AngleAxisd step(coning(t, spinHz, 0.5).conjugate() *
                                     coning(t + dt, spinHz, 0.5));
        const Eigen::Vector3d acc =
            coning(t + dt, spinHz, 0.5).conjugate() * Eigen::Vector3d(0, 0, 9.81);
        e.update(step.axis() * step.angle() / dt, acc);
        const OrientationError err =
            OrientationError::between(e.orientation(), coning(t + dt, spinHz, 0.5));
        worst = std::max(worst, inclination ? err.inclinationDeg : err.totalDeg);
    }
    return worst;
}

/// The mean body rate over [t, t + dt] of a motion, as an averaging gyroscope reports it: the
/// sum of 50 sub-step rotation vectors, divided by dt. Unlike the rotation vector over the
/// whole period, it misses the coning term.
template <typename Motion> Eigen::Vector3d meanRate(const Motion& q, double t, double dt)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    constexpr int kSteps = 50;
    for (int k = 0; k < kSteps; ++k) {
        const Eigen::AngleAxisd step(q(t + k * dt / kSteps).conjugate() *
                                     q(t + (k + 1) * dt / kSteps));
        sum += step.axis() * step.angle();
    }
    return sum / dt;
}

/// A hand-held recording with known truth: 10 s still, 80 s of turning about every axis with
/// bursts of linear acceleration, 10 s still. The gyroscope bias (not compensated) ramps from
/// (0.3, -0.2, 0.25) to (0.6, 0.1, -0.15) deg/s over the recording; 50 Hz, noise 0.1 deg/s and
/// 0.02 m/s^2 (deterministic).
struct SyntheticRecording {
    std::vector<Eigen::Vector3d> gyr;
    std::vector<Eigen::Vector3d> acc;
    std::vector<Eigen::Quaterniond> truth;
    static constexpr double kDt = 0.02;

    static Eigen::Quaterniond at(double t)
    {
        // Smooth envelope: 0 before 10 s and after 90 s, 1 in between, C2 at the ends.
        auto ramp = [](double x) {
            x = std::clamp(x, 0.0, 1.0);
            return x * x * x * (10 - 15 * x + 6 * x * x);
        };
        const double w = ramp((t - 10) / 3) * ramp((90 - t) / 3);
        return Eigen::Quaterniond(
                   Eigen::AngleAxisd(w * 1.5 * std::sin(0.31 * t), Eigen::Vector3d::UnitZ())) *
               Eigen::Quaterniond(
                   Eigen::AngleAxisd(w * 0.9 * std::sin(0.83 * t), Eigen::Vector3d::UnitY())) *
               Eigen::Quaterniond(
                   Eigen::AngleAxisd(w * 1.2 * std::sin(1.37 * t), Eigen::Vector3d::UnitX()));
    }

    SyntheticRecording()
    {
        std::mt19937_64 rng(5);
        std::normal_distribution<double> unit(0.0, 1.0);
        const int n = 5000;
        const Eigen::Vector3d b0 = Eigen::Vector3d(0.3, -0.2, 0.25) * kDeg;
        const Eigen::Vector3d b1 = Eigen::Vector3d(0.6, 0.1, -0.15) * kDeg;
        for (int k = 0; k < n; ++k) {
            const double t = k * kDt;
            const double f = static_cast<double>(k) / n;
            const Eigen::Vector3d noiseW(unit(rng), unit(rng), unit(rng));
            const Eigen::Vector3d noiseA(unit(rng), unit(rng), unit(rng));
            gyr.emplace_back(meanRate(at, t, kDt) + (1 - f) * b0 + f * b1 + 0.1 * kDeg * noiseW);
            // Linear acceleration: 2 m/s^2 horizontal bursts, 1.5 s every 7 s, in motion only.
            const double tm = t + kDt / 2;
            const bool burst = tm > 12 && tm < 88 && std::fmod(tm, 7.0) < 1.5;
            const Eigen::Vector3d linear =
                burst ? Eigen::Vector3d(2.0 * std::sin(4 * tm), 2.0 * std::cos(3 * tm), 0.5)
                      : Eigen::Vector3d::Zero();
            acc.emplace_back(at(tm).conjugate() * (Eigen::Vector3d(0, 0, 9.81) + linear) +
                             0.02 * noiseA);
            truth.push_back(at(t + kDt));
        }
    }

    /// Inclination RMSE (deg) of a track over the whole recording.
    double inclinationRmse(const std::vector<Eigen::Quaterniond>& q) const
    {
        double sum = 0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const double e = OrientationError::between(q[i], truth[i]).inclinationDeg;
            sum += e * e;
        }
        return std::sqrt(sum / static_cast<double>(q.size()));
    }
};

std::filesystem::path broadFile(const char* name)
{
    return std::filesystem::path(INERTIALAB_TEST_DATA) / "broad" / name;
}

} // namespace

class TstOrientation : public QObject {
    Q_OBJECT
private slots:
    void exactIntegratesAConingMotionExactly()
    {
        // A body spinning at 2 rev/s about its own x axis while that axis precesses about
        // earth z at 0.5 rev/s: the body rate is not constant in direction, so any
        // integrator with an order or a small-angle error drifts. At 1 kHz and with the rate
        // sampled mid-interval the exact increment stays within 0.01 deg over 10 s.
        const double spin = 2 * 2 * std::numbers::pi;
        const double prec = 0.5 * 2 * std::numbers::pi;
        auto truth = [&](double t) {
            return Eigen::Quaterniond(Eigen::AngleAxisd(prec * t, Eigen::Vector3d::UnitZ())) *
                   Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())) *
                   Eigen::Quaterniond(Eigen::AngleAxisd(spin * t, Eigen::Vector3d::UnitX()));
        };
        const double dt = 0.001;
        ExactIntegrator e(dt);
        e.reset(truth(0));
        double worst = 0;
        for (int k = 0; k < 10000; ++k) {
            const double t = k * dt;
            // Body rate = 2 log(q(t)^-1 q(t + dt)) / dt: what a perfect gyro averages.
            const Eigen::AngleAxisd step(truth(t).conjugate() * truth(t + dt));
            e.update(step.axis() * step.angle() / dt, Eigen::Vector3d::Zero());
            worst =
                std::max(worst, OrientationError::between(e.orientation(), truth(t + dt)).totalDeg);
        }
        QVERIFY2(worst < 0.01, qPrintable(QString::number(worst)));
    }

    void singleEqualsExactAboutOneAxis()
    {
        // About one fixed body axis no order matters: single equals exact to rounding.
        SingleOrderEstimator single(0.02, RotationOrder::ZYX);
        ExactIntegrator exact(0.02);
        const Eigen::Quaterniond start(
            Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
        single.reset(start);
        exact.reset(start);
        for (int k = 0; k < 500; ++k) {
            const Eigen::Vector3d w(0, 0, 3.0); // rad/s about body z
            single.update(w, {});
            exact.update(w, {});
        }
        QVERIFY(OrientationError::between(single.orientation(), exact.orientation()).totalDeg <
                1e-9);
    }

    void singleComposesOnTheBodySide()
    {
        // Yaw 90 deg, then roll 90 deg about the body's own x axis (which by then points along
        // earth y). A gyro measures about body axes, so the result is Rz(90) Rx(90); composing
        // each increment on the earth side (the thesis's eq 3.12) would give Rx(90) Rz(90).
        SingleOrderEstimator e(0.01);
        e.reset(Eigen::Quaterniond::Identity());
        const double rate = (std::numbers::pi / 2) / 1.0; // 90 deg over 1 s
        for (int k = 0; k < 100; ++k) {
            e.update({0, 0, rate}, {});
        }
        for (int k = 0; k < 100; ++k) {
            e.update({rate, 0, 0}, {});
        }
        const Eigen::Quaterniond expected =
            Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())) *
            Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()));
        QVERIFY(OrientationError::between(e.orientation(), expected).totalDeg < 1e-6);
    }

    void rotationOrderMattersAndOptimalHelps()
    {
        // 50 Hz coning at 1.5 rev/s spin: every fixed order drifts; the exact increment does
        // not; the optimal order, choosing by gravity, stays closer than the thesis's Z-X-Y.
        ExactIntegrator exact(0.02);
        SingleOrderEstimator zxy(0.02, RotationOrder::ZXY);
        SingleOrderEstimator zyx(0.02, RotationOrder::ZYX);
        OptimalOrderEstimator optimal(0.02);
        const double eExact = worstOnConing(exact, 50, 20, 1.5, true);
        const double eZxy = worstOnConing(zxy, 50, 20, 1.5, true);
        const double eZyx = worstOnConing(zyx, 50, 20, 1.5, true);
        const double eOptimal = worstOnConing(optimal, 50, 20, 1.5, true);
        qInfo("coning 20 s at 50 Hz, worst inclination error deg: exact %.4f, Z-X-Y %.2f, Z-Y-X "
              "%.2f, optimal "
              "%.2f",
              eExact, eZxy, eZyx, eOptimal);
        QVERIFY(eExact < 1e-6);
        QVERIFY(eZxy > 0.5 && eZyx > 0.5);
        QVERIFY(std::abs(eZxy - eZyx) > 0.01); // the order changes the result
        QVERIFY(eOptimal < eZxy);
        std::size_t total = 0;
        for (const std::size_t w : optimal.wins()) {
            total += w;
        }
        QCOMPARE(total, std::size_t(1000));
    }

    void filterLearnsTheBiasAtRest()
    {
        // Still and level, with 0.5 deg/s of uncompensated bias on each axis: after 20 s the
        // filter holds the bias to 0.02 deg/s and the inclination to a fraction of a degree
        // (pure integration would have tilted 10 degrees).
        GravityFilter f(0.02);
        f.reset(Eigen::Quaterniond::Identity());
        const Eigen::Vector3d bias = Eigen::Vector3d::Constant(0.5 * kDeg);
        for (int k = 0; k < 1000; ++k) {
            f.update(bias, {0, 0, 9.81});
        }
        QVERIFY(f.atRest());
        QVERIFY2((f.biasRadS() - bias).norm() / kDeg < 0.02,
                 qPrintable(QString::number((f.biasRadS() - bias).norm() / kDeg)));
        QVERIFY(OrientationError::between(f.orientation(), Eigen::Quaterniond::Identity())
                    .inclinationDeg < 0.5);
    }

    void filterRejectsABriefLinearAcceleration()
    {
        // A 1 s push of 2 m/s^2 forward while level: the accelerometer tilts by 11.5 deg, the
        // estimate (5 s low-pass in the inertial frame) by less than a fifth of that (1.61
        // measured).
        GravityFilter f(0.02);
        f.reset(Eigen::Quaterniond::Identity());
        double worst = 0;
        for (int k = 0; k < 500; ++k) {
            const bool push = k >= 200 && k < 250;
            f.update(Eigen::Vector3d::Zero(), {push ? 2.0 : 0.0, 0, 9.81});
            worst = std::max(
                worst, OrientationError::between(f.orientation(), Eigen::Quaterniond::Identity())
                           .inclinationDeg);
        }
        qInfo("a 1 s push of 2 m/s^2 tilts the estimate by %.2f deg at most", worst);
        QVERIFY2(worst < 2.0, qPrintable(QString::number(worst)));
    }

    void filterAddsTheConingTermOfAveragedRates()
    {
        // A gyroscope that averages the rate over each period loses the second-order coning
        // part of the rotation; the filter adds it back (two-sample term). Heading cannot be
        // corrected from gravity, so the total error shows it: 20 s of 1.5 rev/s coning.
        auto truth = [](double t) { return coning(t, 1.5, 0.5); };
        auto run = [&](bool coningTerm) {
            GravityFilterParams p;
            p.coningCorrection = coningTerm;
            GravityFilter f(0.02, p);
            f.reset(truth(0));
            double worst = 0;
            for (int k = 0; k < 1000; ++k) {
                const double t = k * 0.02;
                f.update(meanRate(truth, t, 0.02),
                         truth(t + 0.01).conjugate() * Eigen::Vector3d(0, 0, 9.81));
                worst = std::max(
                    worst, OrientationError::between(f.orientation(), truth(t + 0.02)).totalDeg);
            }
            return worst;
        };
        const double with = run(true);
        const double without = run(false);
        qInfo("coning, worst total error: %.3f deg with the coning term, %.3f without", with,
              without);
        QVERIFY(with < 0.2);    // 0.092 measured
        QVERIFY(without > 5.0); // 9.0
    }

    void smootherBeatsTheFilterWithAWanderingBias()
    {
        // The smoother knows both rests, so the bias ramp between them is known at every
        // sample, and its gravity estimate does not lag.
        const SyntheticRecording r;
        const Eigen::Quaterniond initial = InitialAttitude::fromStillWindow(r.acc, 0, 250);
        const double filter =
            r.inclinationRmse(GravityFilter(SyntheticRecording::kDt).track(r.gyr, r.acc, initial));
        const double smoother = r.inclinationRmse(
            RecordingSmoother(SyntheticRecording::kDt).track(r.gyr, r.acc, initial));
        const double exact = r.inclinationRmse(
            ExactIntegrator(SyntheticRecording::kDt).track(r.gyr, r.acc, initial));
        qInfo("synthetic 100 s, inclination RMSE: exact %.3f, filter %.3f, smoother %.3f deg",
              exact, filter, smoother);
        // Measured 12.3, 1.01 and 0.47: the bursts (11 deg of apparent tilt) dominate both.
        QVERIFY(exact > 5.0);
        QVERIFY(filter < 1.2);
        QVERIFY(smoother < 0.6 * filter);
        QVERIFY(smoother < 0.55);
    }

    void smootherAloneIsTheFilterLive()
    {
        // Fed one sample at a time (a live stream has no future) the smoother is the filter.
        const SyntheticRecording r;
        GravityFilter f(SyntheticRecording::kDt);
        RecordingSmoother s(SyntheticRecording::kDt);
        f.reset(Eigen::Quaterniond::Identity());
        s.reset(Eigen::Quaterniond::Identity());
        for (std::size_t i = 0; i < 1000; ++i) {
            f.update(r.gyr[i], r.acc[i]);
            s.update(r.gyr[i], r.acc[i]);
        }
        QVERIFY(f.orientation().isApprox(s.orientation(), 1e-12));
    }

    void sessionOrientationRunsNodesInParallelAsAlone()
    {
        // Three nodes on two threads give what each node gives on its own; progress counts
        // them; a NaN names its node and sample; a cancel stops the run.
        const SyntheticRecording r;
        std::vector<Eigen::Vector3d> turned = r.gyr;
        for (Eigen::Vector3d& w : turned) {
            w = Eigen::Vector3d(w.y(), -w.x(), w.z());
        }
        const std::vector<NodeSignals> nodes = {
            {1, &r.gyr, &r.acc}, {2, &turned, &r.acc}, {3, &r.gyr, &r.acc}};
        SessionOrientation::Options options;
        options.threads = 2;
        std::vector<std::size_t> progress;
        options.progress = [&](std::size_t done, std::size_t all) {
            QCOMPARE(all, std::size_t(3));
            progress.push_back(done);
        };
        const auto tracks = SessionOrientation::run(nodes, "smoother", 50.0, options);
        QCOMPARE(progress, (std::vector<std::size_t>{1, 2, 3}));
        QCOMPARE(tracks.size(), std::size_t(3));
        const Eigen::Quaterniond initial = SessionOrientation::initialOf(r.gyr, r.acc, 50.0);
        const auto alone = RecordingSmoother(SyntheticRecording::kDt).track(turned, r.acc, initial);
        QCOMPARE(tracks[1].size(), alone.size());
        for (std::size_t i = 0; i < alone.size(); i += 97) {
            QVERIFY(tracks[1][i].isApprox(alone[i], 1e-15));
        }
        QVERIFY(tracks[0].back().isApprox(tracks[2].back(), 1e-15));

        std::vector<Eigen::Vector3d> broken = r.gyr;
        broken[321].z() = std::numeric_limits<double>::quiet_NaN();
        const std::vector<NodeSignals> withNan = {{1, &r.gyr, &r.acc}, {7, &broken, &r.acc}};
        try {
            SessionOrientation::run(withNan, "filter", 50.0);
            QFAIL("NaN accepted");
        } catch (const FormatError& e) {
            QVERIFY2(e.sentence().starts_with("node 7, sample 321"), e.what());
            QCOMPARE(e.position(), std::int64_t(321));
        }
        // Cancel while the first node is being finished: no further node starts.
        std::atomic<bool> cancel{false};
        SessionOrientation::Options one;
        one.threads = 1;
        one.cancel = &cancel;
        std::size_t calls = 0;
        one.progress = [&](std::size_t, std::size_t) {
            ++calls;
            cancel = true;
        };
        QVERIFY_THROWS_EXCEPTION(SessionOrientation::Cancelled,
                                 SessionOrientation::run(nodes, "filter", 50.0, one));
        QCOMPARE(calls, std::size_t(1));
        // What the progress callback throws ends the run and comes back to the caller.
        SessionOrientation::Options throwing;
        throwing.progress = [](std::size_t, std::size_t) { throw Error("stop here."); };
        try {
            SessionOrientation::run(nodes, "exact", 50.0, throwing);
            QFAIL("the callback's error was lost");
        } catch (const Error& e) {
            QCOMPARE(e.sentence(), std::string("stop here."));
        }
        QVERIFY_THROWS_EXCEPTION(Error, SessionOrientation::run(nodes, "nonsense", 50.0));
        const std::vector<Eigen::Vector3d> shorter(r.acc.begin(), r.acc.end() - 1);
        QVERIFY_THROWS_EXCEPTION(
            Error, SessionOrientation::run({{4, &r.gyr, &shorter}}, "smoother", 50.0));
    }

    void initialAttitudeComesFromTheRestBeforeTheFirstMotion()
    {
        // Level for 10 s, then the synthetic motion: the initial orientation is level (the
        // truth at the start), whatever the accelerometer reads later.
        const SyntheticRecording r;
        const Eigen::Quaterniond q = SessionOrientation::initialOf(r.gyr, r.acc, 50.0);
        QVERIFY(OrientationError::between(q, r.truth.front()).inclinationDeg < 0.05);
        // A node that never moves: gravity over the whole recording.
        const std::vector<Eigen::Vector3d> still(100, Eigen::Vector3d::Zero());
        const std::vector<Eigen::Vector3d> tilted(100, Eigen::Vector3d(0, 9.81, 0));
        const Eigen::Quaterniond side = SessionOrientation::initialOf(still, tilted, 50.0);
        QVERIFY(((side * Eigen::Vector3d::UnitY()) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
    }

    void registryKnowsTheEstimatorsAndOrders()
    {
        QCOMPARE(EstimatorRegistry::create("single", 0.02)->id(), std::string("single"));
        QCOMPARE(EstimatorRegistry::create("optimal", 0.02)->id(), std::string("optimal"));
        for (const std::string& id : EstimatorRegistry::ids()) {
            QCOMPARE(EstimatorRegistry::create(id, 0.02)->id(), id);
        }
        auto zyx = EstimatorRegistry::create("single:Z-Y-X", 0.02);
        QVERIFY(dynamic_cast<SingleOrderEstimator*>(zyx.get())->order() == RotationOrder::ZYX);
        QVERIFY_THROWS_EXCEPTION(Error, EstimatorRegistry::create("single:Q-R-S", 0.02));
        for (const RotationOrder o : kAllRotationOrders) {
            QVERIFY(rotationOrderFromString(toString(o)) == o);
        }
    }

    void exponentialIsAccurateNearZero()
    {
        const Eigen::Vector3d v(1e-7, -2e-7, 3e-8);
        const Eigen::Quaterniond q = ExactIntegrator::exp(v);
        QVERIFY(std::abs(q.norm() - 1.0) < 1e-15);
        QVERIFY((Eigen::Vector3d(q.x(), q.y(), q.z()) - 0.5 * v).norm() < 1e-20);
    }

    void initialAttitudeLevelsGravityWithHeadingZero()
    {
        // A node pitched 30 deg nose-up: at rest its accelerometer reads g tilted in its frame.
        const Eigen::Quaterniond pitched(Eigen::AngleAxisd(-30 * kDeg, Eigen::Vector3d::UnitY()));
        const Eigen::Vector3d reading = pitched.conjugate() * Eigen::Vector3d(0, 0, 9.81);
        const Eigen::Quaterniond q = InitialAttitude::fromGravity(reading);
        QVERIFY(((q * reading).normalized() - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
        QVERIFY(OrientationError::between(q, pitched).totalDeg < 1e-9);
    }

    void errorMeasuresFollowBroad()
    {
        const Eigen::Quaterniond ref(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
        // A pure heading offset (earth z): inclination error 0, heading error the offset.
        const Eigen::Quaterniond headingOff =
            Eigen::Quaterniond(Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d::UnitZ())) * ref;
        const OrientationError h = OrientationError::between(headingOff, ref);
        QVERIFY(h.inclinationDeg < 1e-6);
        QVERIFY(std::abs(h.headingDeg - 20) < 1e-9);
        // A pure tilt about earth x: inclination error the tilt, heading 0.
        const Eigen::Quaterniond tilted =
            Eigen::Quaterniond(Eigen::AngleAxisd(5 * kDeg, Eigen::Vector3d::UnitX())) * ref;
        const OrientationError t = OrientationError::between(tilted, ref);
        QVERIFY(std::abs(t.inclinationDeg - 5) < 1e-9);
        QVERIFY(t.headingDeg < 1e-9);
        QVERIFY(std::abs(t.totalDeg - 5) < 1e-9);
    }

    void nonFiniteInputNamesTheSample()
    {
        for (const std::string& id : EstimatorRegistry::ids()) {
            auto e = EstimatorRegistry::create(id, 0.02);
            std::vector<Eigen::Vector3d> gyr(10, Eigen::Vector3d::Zero());
            std::vector<Eigen::Vector3d> acc(10, Eigen::Vector3d(0, 0, 9.81));
            gyr[7].y() = std::numeric_limits<double>::quiet_NaN();
            try {
                e->track(gyr, acc, Eigen::Quaterniond::Identity());
                QFAIL(qPrintable(QString::fromStdString(id) + " accepted NaN"));
            } catch (const FormatError& err) {
                QCOMPARE(err.position(), std::int64_t(7));
                QVERIFY(err.where() == Error::Where::Sample);
            }
            gyr[7].y() = 0.0;
            acc[8].x() = std::numeric_limits<double>::infinity();
            try {
                e->track(gyr, acc, Eigen::Quaterniond::Identity());
                QFAIL(qPrintable(QString::fromStdString(id) + " accepted Inf"));
            } catch (const FormatError& err) {
                QCOMPARE(err.position(), std::int64_t(8));
            }
            acc.pop_back();
            QVERIFY_THROWS_EXCEPTION(Error, e->track(gyr, acc, Eigen::Quaterniond::Identity()));
        }
        QVERIFY_THROWS_EXCEPTION(Error, EstimatorRegistry::create("nonsense", 0.02));
    }

    void broadTrialReads()
    {
        const BroadTrial t = BroadTrial::load(broadFile("07_undisturbed_fast_rotation_B.hdf5"));
        QVERIFY(std::abs(t.rateHz - 285.714) < 0.01);
        QVERIFY(t.size() > 10000);
        QCOMPARE(t.acc.size(), t.size());
        QCOMPARE(t.reference.size(), t.size());
        // At rest the accelerometer reads 1 g; the reference quaternions are unit.
        QVERIFY(std::abs(t.acc[10].norm() - 9.81) < 0.3);
        std::size_t valid = 0;
        std::size_t moving = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            valid += t.referenceValid[i];
            moving += t.movement[i];
        }
        QVERIFY(valid > t.size() / 2);
        QVERIFY(moving > t.size() / 4);
    }

    void badBroadFilesAreNamed()
    {
        QTemporaryDir dir;
        const std::filesystem::path text = dir.filePath("not.hdf5").toStdString();
        std::ofstream(text) << "this is not HDF5\n";
        try {
            BroadTrial::load(text);
            QFAIL("a text file read as HDF5");
        } catch (const FormatError& e) {
            QCOMPARE(e.file(), text);
            QVERIFY(e.sentence().find("HDF5") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(FormatError,
                                 BroadTrial::load(dir.filePath("missing.hdf5").toStdString()));
    }

    void implausibleBroadFilesAreRefusedBeforeAllocating()
    {
        // Issue 22: a sampling_rate of inf or 1e300 crashed `benchmark broad`, 1e-300 never
        // ended; a dataset declared with 1e10 rows was a bare std::bad_alloc.
        QTemporaryDir dir;
        for (const double rate :
             {std::numeric_limits<double>::infinity(), 1e300, 1e-300, 0.5, 20000.0, std::nan("")}) {
            const std::filesystem::path copy = dir.filePath("rate.hdf5").toStdString();
            std::filesystem::copy_file(broadFile("07_undisturbed_fast_rotation_B.hdf5"), copy,
                                       std::filesystem::copy_options::overwrite_existing);
            const hid_t f = H5Fopen(copy.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
            QVERIFY(f >= 0);
            const hid_t a = H5Aopen_by_name(f, "/", "sampling_rate", H5P_DEFAULT, H5P_DEFAULT);
            QVERIFY(a >= 0);
            QVERIFY(H5Awrite(a, H5T_NATIVE_DOUBLE, &rate) >= 0);
            H5Aclose(a);
            H5Fclose(f);
            try {
                BroadTrial::load(copy);
                QFAIL(qPrintable(QString("a sampling_rate of %1 was taken").arg(rate)));
            } catch (const FormatError& e) {
                QCOMPARE(e.file(), copy);
                QVERIFY2(e.sentence().find("sampling_rate") != std::string::npos,
                         e.sentence().c_str());
            }
        }
        // 1e10 rows declared, none written (HDF5 allocates late): refused by the count alone.
        const std::filesystem::path huge = dir.filePath("huge.hdf5").toStdString();
        const hid_t f = H5Fcreate(huge.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        QVERIFY(f >= 0);
        const hid_t scalar = H5Screate(H5S_SCALAR);
        const hid_t attr =
            H5Acreate2(f, "sampling_rate", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
        const double rate = 100.0;
        H5Awrite(attr, H5T_NATIVE_DOUBLE, &rate);
        H5Aclose(attr);
        H5Sclose(scalar);
        const hsize_t dims[2] = {10'000'000'000ULL, 3};
        const hid_t space = H5Screate_simple(2, dims, nullptr);
        const hid_t set = H5Dcreate2(f, "imu_gyr", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT);
        QVERIFY(set >= 0);
        H5Dclose(set);
        H5Sclose(space);
        H5Fclose(f);
        QVERIFY(std::filesystem::file_size(huge) < 100'000);
        try {
            BroadTrial::load(huge);
            QFAIL("a dataset of 1e10 rows was read");
        } catch (const FormatError& e) {
            QVERIFY2(e.sentence().find("10000000000 rows") != std::string::npos,
                     e.sentence().c_str());
        }
    }

    void aFileThatCrashesLibhdf5IsASentence()
    {
        // Found by fuzzing: libhdf5 1.10.8 segfaults opening a dataset of this file (a shared
        // message past the file's end), in the release build. load() reads in a child.
        const std::filesystem::path file =
            std::filesystem::path(INERTIALAB_TEST_DATA) /
            "../fuzz/upstream/broad_hdf5/libhdf5-segfaults-in-H5Dopen2-shared-message.hdf5";
        QVERIFY(std::filesystem::exists(file));
        try {
            BroadTrial::load(file);
            QFAIL("a damaged file was read");
        } catch (const FormatError& e) {
            QCOMPARE(e.file(), file);
            QVERIFY2(!e.sentence().empty(), e.what());
        }
        // And the process goes on reading good files.
        QVERIFY(BroadTrial::load(broadFile("07_undisturbed_fast_rotation_B.hdf5")).size() > 1000);
    }

    void estimatorsOnBroadMatchTheirMeasuredFigures_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("estimator");
        QTest::addColumn<double>("boundDeg");
        // Bounds: each estimator's measured inclination RMSE at 47.6 Hz (docs/algorithms.md)
        // plus about 10 %. Fast rotations are where a fixed rotation order fails. (The filter's
        // comments said 0.659 and 1.027 with bounds 0.73 and 1.13 while it measured 0.728 and
        // 1.097, as docs/algorithms.md shows: re-set at issue 19.)
        const char* fast = "07_undisturbed_fast_rotation_B.hdf5";
        const char* tapping = "24_disturbed_tapping_A.hdf5";
        QTest::newRow("07 single") << fast << "single" << 93.0;        // 84.90
        QTest::newRow("07 optimal") << fast << "optimal" << 5.0;       // 4.49
        QTest::newRow("07 exact") << fast << "exact" << 3.9;           // 3.549
        QTest::newRow("24 single") << tapping << "single" << 19.4;     // 17.62
        QTest::newRow("24 optimal") << tapping << "optimal" << 1.2;    // 1.085
        QTest::newRow("24 exact") << tapping << "exact" << 2.2;        // 1.923
        QTest::newRow("07 filter") << fast << "filter" << 1.21;        // 1.097
        QTest::newRow("24 filter") << tapping << "filter" << 0.80;     // 0.728
        QTest::newRow("07 smoother") << fast << "smoother" << 1.06;    // 0.966
        QTest::newRow("24 smoother") << tapping << "smoother" << 0.56; // 0.509
    }
    void estimatorsOnBroadMatchTheirMeasuredFigures()
    {
        QFETCH(QString, file);
        QFETCH(QString, estimator);
        QFETCH(double, boundDeg);
        const BroadTrial t = BroadTrial::load(broadFile(file.toStdString().c_str()));
        const auto data = BroadEvaluation::prepare(t, 50.0);
        QVERIFY(std::abs(data.rateHz - 47.62) < 0.01); // 285.714 / 6
        const BroadScore s = BroadEvaluation::score(data, estimator.toStdString());
        qInfo("%s: %s %.3f deg inclination RMSE at %.2f Hz over %zu samples", qPrintable(file),
              qPrintable(estimator), s.inclinationRmseDeg, s.rateHz, s.samples);
        QVERIFY(s.samples > 1000);
        QVERIFY(s.inclinationRmseDeg < boundDeg);
        QVERIFY(s.inclinationRmseDeg > 0.8 * boundDeg / 1.1); // and no sudden, unexplained gain
    }

    void optimalBeatsSingleAndRecordsItsOrders()
    {
        const BroadTrial t = BroadTrial::load(broadFile("07_undisturbed_fast_rotation_B.hdf5"));
        const auto data = BroadEvaluation::prepare(t, 50.0);
        OptimalOrderEstimator optimal(1.0 / data.rateHz);
        optimal.track(data.gyr, data.acc, data.initial);
        QCOMPARE(optimal.orders().size(), data.gyr.size());
        // Every order wins somewhere in fast hand-held rotations.
        for (const std::size_t w : optimal.wins()) {
            QVERIFY(w > 0);
        }
    }
};

QTEST_APPLESS_MAIN(TstOrientation)
#include "tst_orientation.moc"
