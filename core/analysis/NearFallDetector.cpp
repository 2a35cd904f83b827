#include "core/analysis/NearFallDetector.h"

#include "core/orientation/ButterworthLowPass.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace inertialab {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double percentile(std::vector<double> v, double p)
{
    if (v.empty()) {
        return 0.0;
    }
    const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0)
{
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
    return buffer;
}

} // namespace

NearFallDetector::Result NearFallDetector::detect(const CalibratedStream& trunk,
                                                  const CalibratedStream& waist, double rateHz,
                                                  const Params& params)
{
    Result result;
    const std::size_t n = std::min(trunk.size(), waist.size());
    const auto second = static_cast<std::size_t>(std::lround(rateHz));
    if (!(rateHz > 0.0) || n < 3 * second) {
        return result;
    }
    const double dt = 1.0 / rateHz;
    const double tau = std::numbers::sqrt2 / (2.0 * std::numbers::pi * params.lowPassHz);

    // Trunk angular velocity, smoothed without delay, and its rate of change.
    std::vector<Eigen::Vector3d> w(trunk.gyr.begin(), trunk.gyr.begin() + static_cast<long>(n));
    ButterworthLowPass<Eigen::Vector3d>(tau, dt).filterForwardBackward(w);
    std::vector<double> omega(n);
    std::vector<double> alpha(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        omega[i] = w[i].norm() * kDeg;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
        alpha[i] = (w[i + 1] - w[i - 1]).norm() / (2.0 * dt) * kDeg;
    }
    // The trunk's attitude, from gravity in the accelerometer smoothed over ~0.3 s; and the
    // waist's acceleration beyond 1 g.
    std::vector<Eigen::Vector3d> down(trunk.acc.begin(), trunk.acc.begin() + static_cast<long>(n));
    ButterworthLowPass<Eigen::Vector3d>(0.3, dt).filterForwardBackward(down);
    std::vector<double> waistG(n);
    for (std::size_t i = 0; i < n; ++i) {
        down[i].normalize();
        waistG[i] = std::abs(waist.acc[i].norm() - kStandardGravity) / kStandardGravity;
    }
    auto tiltBetween = [&](std::size_t x, std::size_t y) {
        return std::acos(std::clamp(down[x].dot(down[y]), -1.0, 1.0)) * kDeg;
    };

    // The person's own level while moving.
    std::vector<double> movingAlpha;
    std::vector<double> movingOmega;
    std::vector<double> movingWaist;
    for (std::size_t i = 0; i < n; ++i) {
        if (omega[i] > params.motionDegS) {
            movingAlpha.push_back(alpha[i]);
            movingOmega.push_back(omega[i]);
            movingWaist.push_back(waistG[i]);
        }
    }
    Baseline& base = result.baseline;
    base.alphaDegS2 = percentile(movingAlpha, params.baselinePercentile);
    base.omegaDegS = percentile(movingOmega, params.baselinePercentile);
    base.waistAccG = percentile(movingWaist, params.baselinePercentile);
    base.alphaThresholdDegS2 =
        std::max(params.alphaFloorDegS2, params.alphaFactor * base.alphaDegS2);

    // Peaks of angular acceleration beyond the threshold, one per merge window.
    const auto merge = std::max<std::size_t>(1, static_cast<std::size_t>(params.mergeS * rateHz));
    const auto within = static_cast<std::size_t>(params.recoverWithinS * rateHz);
    const auto hold =
        std::max<std::size_t>(1, static_cast<std::size_t>(params.holdUprightS * rateHz));
    std::size_t i = 1;
    while (i + 1 < n) {
        if (alpha[i] < base.alphaThresholdDegS2) {
            ++i;
            continue;
        }
        // The largest within the merge window.
        std::size_t peak = i;
        const std::size_t windowEnd = std::min(n, i + merge);
        for (std::size_t k = i; k < windowEnd; ++k) {
            if (alpha[k] > alpha[peak]) {
                peak = k;
            }
        }
        i = windowEnd;
        double peakOmega = 0.0;
        double peakWaist = 0.0;
        const std::size_t around0 = peak > second ? peak - second : 0;
        const std::size_t around1 = std::min(n, peak + second);
        for (std::size_t k = around0; k < around1; ++k) {
            peakOmega = std::max(peakOmega, omega[k]);
            peakWaist = std::max(peakWaist, waistG[k]);
        }
        if (peakOmega < params.omegaFloorDegS) {
            continue;
        }
        // Where the loss of balance began: back from the peak to where the trunk was still
        // turning slowly (at most a second).
        std::size_t begin = peak;
        while (begin > around0 && omega[begin - 1] > params.motionDegS) {
            --begin;
        }
        // Upright again: the trunk back within `uprightDeg` of its attitude before the loss of
        // balance (half a second before it began) and turning slowly, held.
        const std::size_t before = begin > second / 2 ? begin - second / 2 : 0;
        std::size_t end = 0;
        std::size_t run = 0;
        for (std::size_t k = peak; k < std::min(n, peak + within + hold); ++k) {
            const bool upright =
                tiltBetween(k, before) < params.uprightDeg && omega[k] < 2.0 * params.motionDegS;
            run = upright ? run + 1 : 0;
            if (run >= hold) {
                end = k + 1 - run;
                break;
            }
        }
        if (end == 0 || end > peak + within) {
            continue; // not back upright: lying, sitting, bending on, or a fall
        }
        Candidate c;
        c.begin = begin;
        c.end = std::max(end, peak + 1);
        c.peak = peak;
        c.peakAlphaDegS2 = alpha[peak];
        c.peakOmegaDegS = peakOmega;
        c.peakWaistAccG = peakWaist;
        c.score = alpha[peak] / base.alphaThresholdDegS2;
        c.recoveredAfterS = static_cast<double>(end - peak) / rateHz;
        c.reason =
            format("The trunk's turning sped up at %.0f deg/s^2, %.1f times this person's usual "
                   "level while moving ",
                   c.peakAlphaDegS2, c.peakAlphaDegS2 / std::max(1.0, base.alphaDegS2)) +
            format("(%.0f deg/s^2), and the trunk reached %.0f deg/s; ", base.alphaDegS2,
                   c.peakOmegaDegS) +
            format("the waist felt %.1f g beyond gravity. Upright again %.1f s later.",
                   c.peakWaistAccG, c.recoveredAfterS);
        i = std::max(i, c.end); // a second jolt before upright again is the same event
        result.candidates.push_back(std::move(c));
    }
    return result;
}

} // namespace inertialab
