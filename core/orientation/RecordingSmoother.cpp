#include "core/orientation/RecordingSmoother.h"

#include "core/orientation/ButterworthLowPass.h"
#include "core/orientation/ExactIntegrator.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

RecordingSmoother::RecordingSmoother(double periodS, RecordingSmootherParams params)
    : params_(params)
    , periodS_(periodS)
    , forward_(periodS, params.forward)
{
}

std::vector<Eigen::Quaterniond> RecordingSmoother::track(const std::vector<Eigen::Vector3d>& gyr,
                                                         const std::vector<Eigen::Vector3d>& acc,
                                                         const Eigen::Quaterniond& initial)
{
    requireSameLength(gyr, acc);
    for (std::size_t i = 0; i < gyr.size(); ++i) {
        requireFinite(gyr[i], acc[i], i);
    }
    const std::vector<char> rest = findRests(gyr, acc, initial);
    std::vector<Eigen::Vector3d> bias = restBias(gyr, rest);
    std::vector<Eigen::Quaterniond> q(gyr.size());
    integrateAndCorrect(gyr, acc, bias, initial, q);
    return q;
}

std::vector<char> RecordingSmoother::findRests(const std::vector<Eigen::Vector3d>& gyr,
                                               const std::vector<Eigen::Vector3d>& acc,
                                               const Eigen::Quaterniond& initial)
{
    const std::size_t n = gyr.size();
    std::vector<char> rest(n, 0);
    forward_.reset(initial);
    // The detector says "rest" once the body has been still for restMinS: the samples of that
    // still run before it were at rest too. Its low-passed gyro lags by restFilterTauS, so it
    // lets go of a rest that long after the motion began: those samples are dropped.
    const auto trim = static_cast<std::size_t>(std::lround(params_.restEndTrimS / periodS_));
    bool wasAtRest = false;
    std::size_t runBegin = 0;
    auto closeRun = [&](std::size_t end) {
        const std::size_t last = end > runBegin + trim ? end - trim : runBegin;
        std::fill(rest.begin() + static_cast<std::ptrdiff_t>(runBegin),
                  rest.begin() + static_cast<std::ptrdiff_t>(last), 1);
    };
    for (std::size_t i = 0; i < n; ++i) {
        forward_.update(gyr[i], acc[i]);
        const bool atRest = forward_.atRest();
        if (atRest && !wasAtRest) {
            const auto still = static_cast<std::size_t>(std::lround(forward_.stillS() / periodS_));
            runBegin = i + 1 >= still ? i + 1 - still : 0;
        } else if (!atRest && wasAtRest) {
            closeRun(i);
        }
        wasAtRest = atRest;
    }
    if (wasAtRest) {
        closeRun(n + trim); // a rest that lasts to the end is not cut short
    }
    forwardBias_ = forward_.biasRadS();
    return rest;
}

std::vector<Eigen::Vector3d> RecordingSmoother::restBias(const std::vector<Eigen::Vector3d>& gyr,
                                                         const std::vector<char>& rest) const
{
    struct Knot {
        double sample;
        Eigen::Vector3d bias;
    };
    std::vector<Knot> knots;
    const std::size_t n = gyr.size();
    for (std::size_t i = 0; i < n;) {
        if (rest[i] == 0) {
            ++i;
            continue;
        }
        const std::size_t begin = i;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (; i < n && rest[i] != 0; ++i) {
            sum += gyr[i];
        }
        const auto count = static_cast<double>(i - begin);
        knots.push_back({0.5 * static_cast<double>(begin + i - 1), sum / count});
    }
    std::vector<Eigen::Vector3d> bias(n, Eigen::Vector3d::Zero());
    if (knots.empty()) {
        // No rest at all: what the forward filter learnt in motion is all there is.
        bias.assign(n, forwardBias_);
        return bias;
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto t = static_cast<double>(i);
        while (k + 1 < knots.size() && knots[k + 1].sample <= t) {
            ++k;
        }
        if (t <= knots.front().sample || k + 1 == knots.size()) {
            bias[i] = t <= knots.front().sample ? knots.front().bias : knots.back().bias;
            continue;
        }
        const double f = (t - knots[k].sample) / (knots[k + 1].sample - knots[k].sample);
        bias[i] = (1.0 - f) * knots[k].bias + f * knots[k + 1].bias;
    }
    return bias;
}

void RecordingSmoother::integrateAndCorrect(const std::vector<Eigen::Vector3d>& gyr,
                                            const std::vector<Eigen::Vector3d>& acc,
                                            const std::vector<Eigen::Vector3d>& bias,
                                            const Eigen::Quaterniond& initial,
                                            std::vector<Eigen::Quaterniond>& q) const
{
    const std::size_t n = gyr.size();
    if (n == 0) {
        return;
    }
    // 1. Strapdown into the almost-inertial frame, with the two-sample coning term.
    Eigen::Quaterniond strapdown = initial.normalized();
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d theta = (gyr[i] - bias[i]) * periodS_;
        Eigen::Vector3d increment = theta;
        if (params_.coningCorrection && i > 0) {
            increment += previous.cross(theta) / 12.0;
        }
        previous = theta;
        strapdown = (strapdown * ExactIntegrator::exp(increment)).normalized();
        q[i] = strapdown;
    }
    // 2. Zero-phase low-pass of the accelerometer in that frame. Each sample is the mean over its
    // period, so it is turned with the orientation half a period back.
    std::vector<Eigen::Vector3d> filtered(n);
    for (std::size_t i = 0; i < n; ++i) {
        filtered[i] = q[i] * (ExactIntegrator::exp(-0.5 * (gyr[i] - bias[i]) * periodS_) * acc[i]);
    }
    ButterworthLowPass<Eigen::Vector3d>(params_.tauAccS, periodS_).filterForwardBackward(filtered);
    // 3. Turn each sample so that the filtered vector points up: the smallest turn, which
    // leaves the heading alone.
    Eigen::Quaterniond correction = Eigen::Quaterniond::Identity();
    for (std::size_t i = 0; i < n; ++i) {
        if (filtered[i].allFinite() && filtered[i].norm() > 1e-9) {
            correction = Eigen::Quaterniond::FromTwoVectors(filtered[i], Eigen::Vector3d::UnitZ());
        }
        q[i] = (correction * q[i]).normalized();
    }
}

} // namespace inertialab
