#include "core/analysis/NearFallDetector.h"

#include "core/orientation/ButterworthLowPass.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace inertialab {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// What the detector reads from one node: angular speed and its rate of change (deg/s,
/// deg/s^2, gyro low-passed without delay) and the direction of gravity (accelerometer
/// low-passed over ~0.3 s), which gives the node's attitude change between two samples.
struct NodeSignals {
    std::vector<double> omega;
    std::vector<double> alpha;
    std::vector<Eigen::Vector3d> down;

    NodeSignals(const CalibratedStream& s, std::size_t n, double rateHz, double lowPassHz)
        : omega(n)
        , alpha(n, 0.0)
        , down(s.acc.begin(), s.acc.begin() + static_cast<long>(n))
    {
        const double dt = 1.0 / rateHz;
        const double tau = std::numbers::sqrt2 / (2.0 * std::numbers::pi * lowPassHz);
        std::vector<Eigen::Vector3d> w(s.gyr.begin(), s.gyr.begin() + static_cast<long>(n));
        ButterworthLowPass<Eigen::Vector3d>(tau, dt).filterForwardBackward(w);
        for (std::size_t i = 0; i < n; ++i) {
            omega[i] = w[i].norm() * kDeg;
        }
        for (std::size_t i = 1; i + 1 < n; ++i) {
            alpha[i] = (w[i + 1] - w[i - 1]).norm() / (2.0 * dt) * kDeg;
        }
        ButterworthLowPass<Eigen::Vector3d>(0.3, dt).filterForwardBackward(down);
        for (Eigen::Vector3d& d : down) {
            d.normalize();
        }
    }
    /// Attitude change between samples x and y, deg.
    double tilt(std::size_t x, std::size_t y) const
    {
        return std::acos(std::clamp(down[x].dot(down[y]), -1.0, 1.0)) * kDeg;
    }
};

/// A percentile of a node's angular acceleration over its movement samples, leaving out one
/// stretch of samples: the baseline an event is judged against must not contain the event
/// (in a 15-s trial the event would otherwise be most of the movement, and set its own bar).
/// O(n log n) once, O(k log n) per query for a stretch of k samples.
class LeaveOutPercentile {
public:
    LeaveOutPercentile(const NodeSignals& s, double motionDegS)
        : signals_(s)
        , motionDegS_(motionDegS)
    {
        for (std::size_t i = 0; i < s.alpha.size(); ++i) {
            if (s.omega[i] > motionDegS) {
                sorted_.push_back(s.alpha[i]);
            }
        }
        std::sort(sorted_.begin(), sorted_.end());
    }
    /// The p-th percentile of the movement samples outside [from, to).
    double at(double p, std::size_t from, std::size_t to) const
    {
        std::vector<double> left;
        for (std::size_t i = from; i < to && i < signals_.alpha.size(); ++i) {
            if (signals_.omega[i] > motionDegS_) {
                left.push_back(signals_.alpha[i]);
            }
        }
        std::sort(left.begin(), left.end());
        const std::size_t kept = sorted_.size() - left.size();
        if (kept == 0) {
            return 0.0;
        }
        const auto rank = static_cast<std::size_t>(p * static_cast<double>(kept - 1));
        // The smallest value with more than `rank` kept samples at or below it.
        std::size_t lo = 0;
        std::size_t hi = sorted_.size() - 1;
        auto keptUpTo = [&](double v) {
            return static_cast<std::size_t>(
                (std::upper_bound(sorted_.begin(), sorted_.end(), v) - sorted_.begin()) -
                (std::upper_bound(left.begin(), left.end(), v) - left.begin()));
        };
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            if (keptUpTo(sorted_[mid]) > rank) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        return sorted_[lo];
    }
    double whole(double p) const { return at(p, 0, 0); }

private:
    const NodeSignals& signals_;
    double motionDegS_;
    std::vector<double> sorted_;
};

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0)
{
    char buffer[200];
    std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
    return buffer;
}

} // namespace

const char* toKey(NearFallDetector::Kind kind)
{
    return kind == NearFallDetector::Kind::Fall ? "fall" : "near-fall";
}

NearFallDetector::Result NearFallDetector::detect(const Inputs& in, double rateHz,
                                                  const Params& params)
{
    Result result;
    if (in.trunk == nullptr || !(rateHz > 0.0) || !std::isfinite(rateHz)) {
        return result;
    }
    std::size_t n = in.trunk->size();
    auto shorten = [&](const CalibratedStream* s) {
        if (s != nullptr) {
            n = std::min(n, s->size());
        }
    };
    shorten(in.waist);
    for (const CalibratedStream* s : in.thighs) {
        shorten(s);
    }
    for (const CalibratedStream* s : in.calves) {
        shorten(s);
    }
    const auto second = static_cast<std::size_t>(std::lround(rateHz));
    if (n < 3 * second) {
        return result;
    }
    auto samples = [&](double s) { return static_cast<std::size_t>(std::lround(s * rateHz)); };

    const NodeSignals trunk(*in.trunk, n, rateHz, params.lowPassHz);
    std::vector<NodeSignals> body{trunk}; // [0] trunk, [1] pelvis when there is a waist node
    if (in.waist != nullptr) {
        body.emplace_back(*in.waist, n, rateHz, params.lowPassHz);
    }
    std::vector<NodeSignals> thighs;
    std::vector<NodeSignals> legs; // thighs and calves: the stepping response
    for (const CalibratedStream* s : in.thighs) {
        if (s != nullptr) {
            thighs.emplace_back(*s, n, rateHz, params.lowPassHz);
            legs.push_back(thighs.back());
        }
    }
    for (const CalibratedStream* s : in.calves) {
        if (s != nullptr) {
            legs.emplace_back(*s, n, rateHz, params.lowPassHz);
        }
    }
    std::vector<double> waistG(n, 0.0);
    if (in.waist != nullptr) {
        for (std::size_t i = 0; i < n; ++i) {
            waistG[i] = std::abs(in.waist->acc[i].norm() - kStandardGravity) / kStandardGravity;
        }
    }
    std::vector<LeaveOutPercentile> levels;
    levels.reserve(body.size());
    for (const NodeSignals& s : body) {
        levels.emplace_back(s, params.motionDegS);
    }

    // The whole recording's level, for the panel (candidates use their own, below).
    {
        Baseline& base = result.baseline;
        base.alphaDegS2 = levels[0].whole(params.baselinePercentile);
        std::vector<double> om;
        std::vector<double> wg;
        for (std::size_t i = 0; i < n; ++i) {
            if (trunk.omega[i] > params.motionDegS) {
                om.push_back(trunk.omega[i]);
                wg.push_back(waistG[i]);
            }
        }
        auto pct = [&](std::vector<double>& v) {
            if (v.empty()) {
                return 0.0;
            }
            const auto k = static_cast<std::size_t>(params.baselinePercentile *
                                                    static_cast<double>(v.size() - 1));
            std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
            return v[k];
        };
        base.omegaDegS = pct(om);
        base.waistAccG = pct(wg);
        base.alphaThresholdDegS2 =
            std::max(params.alphaFloorDegS2, params.alphaFactor * base.alphaDegS2);
    }

    const std::size_t merge = std::max<std::size_t>(1, samples(params.mergeS));
    const std::size_t exclude = samples(std::max(0.0, params.excludeAroundS));
    const std::size_t within = samples(params.recoverWithinS);
    const std::size_t holdUp = std::max<std::size_t>(1, samples(params.holdUprightS));
    const std::size_t holdDown = std::max<std::size_t>(1, samples(params.holdDownS));
    const std::size_t gap = std::max<std::size_t>(1, samples(0.2));
    auto aboveFloor = [&](std::size_t k) {
        for (const NodeSignals& s : body) {
            if (s.alpha[k] >= params.alphaFloorDegS2) {
                return true;
            }
        }
        return false;
    };
    std::size_t i = 1;
    while (i + 1 < n) {
        // An excursion beyond the floor on the trunk or the pelvis: from here until both have
        // stayed under it for 0.2 s (at most `mergeS`). Its largest peak is judged.
        if (!aboveFloor(i)) {
            ++i;
            continue;
        }
        std::size_t windowEnd = i + 1;
        for (std::size_t under = 0; windowEnd < std::min(n - 1, i + merge); ++windowEnd) {
            under = aboveFloor(windowEnd) ? 0 : under + 1;
            if (under >= gap) {
                windowEnd += 1 - under;
                break;
            }
        }
        // Negative: the whole recording's level, the event included (for comparison only).
        const bool leaveOut = params.excludeAroundS >= 0.0;
        const std::size_t from = !leaveOut ? 0 : i > exclude ? i - exclude : 0;
        const std::size_t to = !leaveOut ? 0 : std::min(n, windowEnd + exclude);
        // Each node against its own level outside this stretch.
        std::size_t peak = i;
        std::size_t by = 0;
        double score = 0.0;
        double threshold = params.alphaFloorDegS2;
        for (std::size_t b = 0; b < body.size(); ++b) {
            const double level = levels[b].at(params.baselinePercentile, from, to);
            const double thr = std::max(params.alphaFloorDegS2, params.alphaFactor * level);
            for (std::size_t k = i; k < windowEnd; ++k) {
                if (body[b].alpha[k] / thr > score) {
                    score = body[b].alpha[k] / thr;
                    peak = k;
                    by = b;
                    threshold = thr;
                }
            }
        }
        i = windowEnd;
        if (score < 1.0) {
            continue;
        }
        const NodeSignals& trigger = body[by];
        const std::size_t around0 = peak > second ? peak - second : 0;
        const std::size_t around1 = std::min(n, peak + second);
        double peakOmega = 0.0;
        double peakWaist = 0.0;
        double peakLeg = 0.0;
        for (std::size_t k = around0; k < around1; ++k) {
            for (const NodeSignals& s : body) {
                peakOmega = std::max(peakOmega, s.omega[k]);
            }
            peakWaist = std::max(peakWaist, waistG[k]);
            for (const NodeSignals& s : legs) {
                peakLeg = std::max(peakLeg, s.omega[k]);
            }
        }
        if (peakOmega < params.omegaFloorDegS) {
            continue;
        }
        // Where the loss of balance began: back from the peak while the trunk or pelvis was
        // already speeding up abruptly (a quarter of the bar), or a leg was (slips and trips
        // move the legs first); at most a second. Voluntary movement before it is not part.
        std::size_t begin = peak;
        auto abrupt = [&](std::size_t k) {
            for (const NodeSignals& s : body) {
                if (s.alpha[k] > 0.25 * threshold) {
                    return true;
                }
            }
            for (const NodeSignals& s : legs) {
                if (s.alpha[k] > 0.5 * threshold) {
                    return true;
                }
            }
            return false;
        };
        while (begin > around0 && abrupt(begin - 1)) {
            --begin;
        }
        // The outcome, against the attitudes just before it began: upright again and steady
        // (walking on is steady enough), or down and still.
        const std::size_t before = begin > second / 10 ? begin - second / 10 : 0;
        std::size_t upRun = 0;
        std::size_t downRun = 0;
        std::size_t end = 0;
        Kind kind = Kind::NearFall;
        // Judged from the fastest turning after the peak on: the body must first have been
        // thrown, then come back (or down).
        auto speed = [&](std::size_t k) {
            double w = 0.0;
            for (const NodeSignals& s : body) {
                w = std::max(w, s.omega[k]);
            }
            return w;
        };
        std::size_t fastest = peak;
        for (std::size_t k = peak; k < around1; ++k) {
            fastest = speed(k) > speed(fastest) ? k : fastest;
        }
        for (std::size_t k = fastest; k < std::min(n, peak + within + holdDown); ++k) {
            bool upright = true;
            bool down = true; // lying: the pelvis as well as the trunk (bent over: the trunk)
            bool still = true;
            for (const NodeSignals& s : body) {
                const double tilt = s.tilt(k, before);
                upright = upright && tilt < params.uprightDeg && s.omega[k] < params.steadyDegS;
                down = down && tilt > params.downDeg;
                still = still && s.omega[k] < params.stillDownDegS;
            }
            for (const NodeSignals& s : thighs) {
                upright = upright && s.tilt(k, before) < params.thighUprightDeg;
            }
            upRun = upright ? upRun + 1 : 0;
            // Lying down on purpose is slower than falling (falls turn the trunk faster than
            // ~180 deg/s: Bourke & Lyons 2008).
            downRun = down && still && peakOmega >= params.fallOmegaDegS ? downRun + 1 : 0;
            if (upRun >= holdUp && k + 1 - upRun <= peak + within) {
                end = k + 1 - upRun;
                break;
            }
            if (downRun >= holdDown) {
                end = k + 1;
                kind = Kind::Fall;
                break;
            }
        }
        if (end == 0) {
            continue; // neither: sitting, bending on, or still tumbling
        }
        Candidate c;
        c.kind = kind;
        c.begin = begin;
        c.end = std::max(end, peak + 1);
        c.peak = peak;
        c.score = score;
        c.trigger = by == 0 ? "trunk" : "pelvis";
        c.peakAlphaDegS2 = trigger.alpha[peak];
        c.peakOmegaDegS = peakOmega;
        c.peakWaistAccG = peakWaist;
        c.peakLegOmegaDegS = peakLeg;
        c.thresholdDegS2 = threshold;
        const double after = static_cast<double>(end - peak) / rateHz;
        (kind == Kind::Fall ? c.downAfterS : c.recoveredAfterS) = after;
        c.reason = "The " + c.trigger + "'s turning sped up at " +
                   format("%.0f deg/s^2, %.1f times the bar for this person (%.0f deg/s^2: ",
                          c.peakAlphaDegS2, score, threshold) +
                   format("%.0f x their usual level elsewhere in the recording, at least %.0f), ",
                          params.alphaFactor, params.alphaFloorDegS2) +
                   format("turning at up to %.0f deg/s", peakOmega);
        if (in.waist != nullptr) {
            c.reason += format("; the waist felt %.1f g beyond gravity", peakWaist);
        }
        if (!legs.empty()) {
            c.reason += format("; the legs turned at up to %.0f deg/s", peakLeg);
        }
        c.reason += kind == Kind::Fall ? format(". Down and still %.1f s later: a fall.", after)
                                       : format(". Upright again %.1f s later.", after);
        i = std::max(i, c.end); // a second jolt before the outcome is the same event
        result.candidates.push_back(std::move(c));
    }
    return result;
}

} // namespace inertialab
