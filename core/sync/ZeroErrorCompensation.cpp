#include "core/sync/ZeroErrorCompensation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

namespace inertialab {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

using Range = std::pair<std::size_t, std::size_t>; ///< samples [first, second)

Eigen::Vector3d meanRate(const CalibratedStream& s, std::size_t begin, std::size_t end)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (std::size_t i = begin; i < end; ++i) {
        sum += s.gyr[i];
    }
    return end > begin ? Eigen::Vector3d(sum / static_cast<double>(end - begin)) : sum;
}

/// Whether the second [begin, end) is quiet: the rate and the acceleration spread little about
/// their means, and the mean rate is near the resting rate (the recording's median: no steady
/// turn).
bool quiet(const CalibratedStream& s, std::size_t begin, std::size_t end,
           const Eigen::Vector3d& resting, const ZeroErrorParams& p)
{
    const Eigen::Vector3d mean = meanRate(s, begin, end);
    Eigen::Vector3d accMean = Eigen::Vector3d::Zero();
    for (std::size_t i = begin; i < end; ++i) {
        accMean += s.acc[i];
    }
    const auto n = static_cast<double>(end - begin);
    accMean /= n;
    Eigen::Vector3d squares = Eigen::Vector3d::Zero();
    Eigen::Vector3d accSquares = Eigen::Vector3d::Zero();
    for (std::size_t i = begin; i < end; ++i) {
        squares += (s.gyr[i] - mean).cwiseAbs2();
        accSquares += (s.acc[i] - accMean).cwiseAbs2();
    }
    const double spread = std::sqrt(squares.maxCoeff() / n) * kDegPerRad;
    const double drift = (mean - resting).cwiseAbs().maxCoeff() * kDegPerRad;
    return spread <= p.quietStdDegS && drift <= p.quietMeanDegS &&
           std::sqrt(accSquares.maxCoeff() / n) <= p.quietAccStdMS2;
}

/// Every run of quiet seconds (1 s windows, half a second apart) of at least one second.
std::vector<Range> quietStretches(const CalibratedStream& s, std::size_t second,
                                  const Eigen::Vector3d& resting, const ZeroErrorParams& p)
{
    std::vector<Range> out;
    const std::size_t step = std::max<std::size_t>(1, second / 2);
    bool inRun = false;
    std::size_t runBegin = 0;
    std::size_t runEnd = 0;
    for (std::size_t i = 0; i + second <= s.size(); i += step) {
        if (quiet(s, i, i + second, resting, p)) {
            if (!inRun || i > runEnd) {
                if (inRun) {
                    out.emplace_back(runBegin, runEnd);
                }
                runBegin = i;
                inRun = true;
            }
            runEnd = i + second;
        }
    }
    if (inRun) {
        out.emplace_back(runBegin, runEnd);
    }
    return out;
}

/// One quiet stretch's estimate: the slope of (integrated rate - tilt from gravity) against
/// time, per axis, and its 1-sigma uncertainty (rad/s). Sway turns the node to and fro by
/// tenths of a degree, which a plain mean over a few seconds takes for zero error; gravity in
/// the accelerometer turns with the node (and with sway's own accelerations, which a slope over
/// the whole stretch mostly averages out: ~0.01 deg/s over 10 s), so the difference leaves the
/// zero error. On a node that is truly still the slope costs ~10 % more noise than a mean.
struct StretchFit {
    Range range;
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    Eigen::Vector3d sigma = Eigen::Vector3d::Constant(1.0);
};

StretchFit fit(const CalibratedStream& s, Range r, double rateHz, const ZeroErrorParams& p)
{
    StretchFit f;
    f.range = r;
    const std::size_t n = r.second - r.first;
    const double dt = 1.0 / rateHz;
    // Gravity's mean direction over the stretch, in the node's frame: the tilt reference.
    Eigen::Vector3d up = Eigen::Vector3d::Zero();
    for (std::size_t i = r.first; i < r.second; ++i) {
        up += s.acc[i].normalized();
    }
    up.normalize();
    // y(t) = integral of the rate - the turn that tilts gravity from `up` to where it is (a
    // turn phi moves gravity to up - phi x up, so v x up = phi across gravity). About gravity
    // nothing tilts: that axis keeps the plain integral.
    const double tMean = 0.5 * static_cast<double>(n - 1) * dt;
    // Two passes over y, computed on the fly: a night's quiet is hours of samples.
    auto eachY = [&](const auto& use) {
        Eigen::Vector3d integral = Eigen::Vector3d::Zero();
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = r.first + k;
            use(static_cast<double>(k) * dt - tMean,
                Eigen::Vector3d(integral - s.acc[i].normalized().cross(up)));
            integral += s.gyr[i] * dt;
        }
    };
    Eigen::Vector3d sxy = Eigen::Vector3d::Zero();
    Eigen::Vector3d sy = Eigen::Vector3d::Zero();
    double stt = 0.0;
    eachY([&](double t, const Eigen::Vector3d& y) {
        sxy += t * y;
        sy += y;
        stt += t * t;
    });
    f.rate = sxy / stt;
    // Uncertainty: the gyro's white noise integrates to a random walk (slope variance 1.2
    // sigma^2 / n); what the line leaves of the tilt (sway's own accelerations) is alike over
    // `swayCorrelationS`, so it counts once per that time, not per sample.
    Eigen::Vector3d noise = Eigen::Vector3d::Zero();
    for (std::size_t i = r.first + 1; i < r.second; ++i) {
        noise += (s.gyr[i] - s.gyr[i - 1]).cwiseAbs2();
    }
    noise = (noise / (2.0 * static_cast<double>(n - 1))).cwiseSqrt();
    Eigen::Vector3d rss = Eigen::Vector3d::Zero();
    const Eigen::Vector3d intercept = sy / static_cast<double>(n);
    eachY([&](double t, const Eigen::Vector3d& y) {
        rss += (y - intercept - f.rate * t).cwiseAbs2();
    });
    const double correlated = std::max(1.0, p.swayCorrelationS * rateHz);
    const Eigen::Vector3d lineSe2 =
        rss / std::max(1.0, static_cast<double>(n) - 2.0) / stt * correlated;
    // A floor (1e-6 deg/s): an ideal node's constant reading would weigh infinitely.
    constexpr double kFloor = 1e-6 / kDegPerRad;
    f.sigma =
        (1.2 * noise.cwiseAbs2() / static_cast<double>(n) + lineSe2).cwiseSqrt().cwiseMax(kFloor);
    return f;
}

std::string degS(double v)
{
    std::ostringstream o;
    o.precision(v < 0.1 ? 3 : 2);
    o << std::fixed << v << " deg/s";
    return o.str();
}

} // namespace

ZeroErrorReport ZeroErrorReport::measure(const CalibratedStream& stream, std::size_t motionOnset,
                                         double rateHz, const ZeroErrorParams& params)
{
    ZeroErrorReport r;
    if (stream.size() == 0) {
        r.measured = false;
        r.note = "the node has no samples, so its zero error cannot be measured.";
        return r;
    }
    const auto window = static_cast<std::size_t>(std::lround(params.windowS * rateHz));
    const auto margin = static_cast<std::size_t>(std::lround(params.marginS * rateHz));
    const auto second = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(rateHz)));
    motionOnset = std::min(motionOnset, stream.size());
    const std::size_t lastBefore = motionOnset > margin ? motionOnset - margin : 0;
    const Eigen::Vector3d resting = medianRate(stream);

    // The stretches to use, the main one first.
    std::vector<Range> used;
    if (lastBefore >= window && quiet(stream, lastBefore - window, lastBefore, resting, params)) {
        // The protocol's window: the 5 s just before the motion, less a margin, reaching back
        // over all the quiet before it (a longer window averages the noise down).
        Range main{lastBefore - window, lastBefore};
        while (main.first >= second &&
               quiet(stream, main.first - second, main.first, resting, params)) {
            main.first -= second;
        }
        used.push_back(main);
    }
    std::vector<Range> stretches = quietStretches(stream, second, resting, params);
    auto seconds = [&](const std::vector<Range>& v) {
        std::size_t n = 0;
        for (const Range& x : v) {
            n += x.second - x.first;
        }
        return n;
    };
    auto overlapsUsed = [&](const Range& x) {
        return std::any_of(used.begin(), used.end(), [&](const Range& u) {
            return x.first < u.second && u.first < x.second;
        });
    };
    if (used.empty()) {
        // Else the longest quiet stretch before the motion, cut at the margin.
        Range best{0, 0};
        for (Range x : stretches) {
            x.second = std::min(x.second, lastBefore);
            if (x.second > x.first && x.second - x.first > best.second - best.first) {
                best = x;
            }
        }
        if (best.second - best.first >= second) {
            used.push_back(best);
        }
    }
    // Too little before the motion: the quiet after it too, nearest the motion first.
    if (seconds(used) < window) {
        std::vector<Range> later;
        for (const Range& x : stretches) {
            if (x.first >= motionOnset && !overlapsUsed(x)) {
                later.push_back(x);
            }
        }
        // Before the motion, what the margin cut off is not wanted; other stretches before it
        // count after the later ones (they are further from the motion's time).
        for (const Range& x : stretches) {
            const Range cut{x.first, std::min(x.second, lastBefore)};
            if (x.first < lastBefore && cut.second - cut.first >= second && !overlapsUsed(cut)) {
                later.push_back(cut);
            }
        }
        for (const Range& x : later) {
            if (seconds(used) >= window) {
                break;
            }
            used.push_back(x);
        }
    }

    if (used.empty()) {
        r.measured = false;
        r.offset = resting;
        r.before = resting;
        // How far the median can be from the zero: the rate's own spread about it (robust).
        Eigen::Vector3d mad;
        std::vector<double> dev(stream.size());
        for (int a = 0; a < 3; ++a) {
            for (std::size_t i = 0; i < stream.size(); ++i) {
                dev[i] = std::abs(stream.gyr[i][a] - resting[a]);
            }
            const auto mid = dev.begin() + static_cast<std::ptrdiff_t>(dev.size() / 2);
            std::nth_element(dev.begin(), mid, dev.end());
            mad[a] = 1.4826 * *mid;
        }
        r.uncertaintyDegS = mad.maxCoeff() * kDegPerRad;
        r.note = "no quiet second in the recording (the node moves all the time), so its zero "
                 "error cannot be measured: the median rate is subtracted instead, uncertain by "
                 "about " +
                 degS(r.uncertaintyDegS) + ".";
        return r;
    }

    // Each stretch's estimate, weighed by its uncertainty, per axis.
    Eigen::Vector3d weights = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::vector<StretchFit> fits;
    for (const Range& x : used) {
        fits.push_back(fit(stream, x, rateHz, params));
        const Eigen::Vector3d w = fits.back().sigma.cwiseAbs2().cwiseInverse();
        weights += w;
        sum += w.cwiseProduct(fits.back().rate);
    }
    r.offset = sum.cwiseQuotient(weights);
    Eigen::Vector3d sigma = weights.cwiseInverse().cwiseSqrt();
    if (fits.size() > 1) {
        // Stretches that disagree beyond their own uncertainty widen it (the bias walks, or
        // the sway was larger than it looked).
        Eigen::Vector3d chi2 = Eigen::Vector3d::Zero();
        for (const StretchFit& f : fits) {
            chi2 += (f.rate - r.offset).cwiseAbs2().cwiseQuotient(f.sigma.cwiseAbs2());
        }
        const Eigen::Vector3d scale =
            (chi2 / static_cast<double>(fits.size() - 1)).cwiseMax(1.0).cwiseSqrt();
        sigma = sigma.cwiseProduct(scale);
    }
    r.uncertaintyDegS = sigma.maxCoeff() * kDegPerRad;
    r.windowBegin = used.front().first;
    r.windowEnd = used.front().second;
    r.quietS = static_cast<double>(seconds(used)) / rateHz;
    r.before = meanRate(stream, r.windowBegin, r.windowEnd);

    // The check: the first quiet stretch of at least 3 s after the motion that the estimate
    // did not use, less half a second at each end (the slow tails of movements pass as quiet).
    Range check{0, 0};
    for (const Range& x : stretches) {
        if (x.first >= std::min(stream.size(), motionOnset + second) &&
            x.first < motionOnset + 60 * second && x.second - x.first >= 3 * second &&
            !overlapsUsed(x)) {
            check = {x.first + second / 2, x.second - second / 2};
            break;
        }
    }
    if (check.second > check.first) {
        r.checkBegin = check.first;
        r.checkEnd = check.second;
        r.after = fit(stream, check, rateHz, params).rate - r.offset;
    } else {
        // Only the stretches used: estimate on the main one's first half, check on its second.
        const std::size_t half = r.windowBegin + (r.windowEnd - r.windowBegin) / 2;
        r.checkBegin = half;
        r.checkEnd = r.windowEnd;
        if (half - r.windowBegin >= 2 && r.windowEnd - half >= 2) {
            r.after = fit(stream, {half, r.windowEnd}, rateHz, params).rate -
                      fit(stream, {r.windowBegin, half}, rateHz, params).rate;
        }
    }

    const bool beforeMotion = r.windowEnd <= lastBefore;
    if (!beforeMotion) {
        r.note = "no quiet second before the motion starts, so the zero error comes from the "
                 "quiet after it (" +
                 degS(r.uncertaintyDegS) + " uncertain).";
    } else if (r.uncertaintyDegS > params.warnAboveDegS) {
        std::ostringstream o;
        o.precision(1);
        o << std::fixed << "the zero error is uncertain by " << degS(r.uncertaintyDegS) << ": only "
          << r.quietS << " s of quiet time to measure it on.";
        r.note = o.str();
    }
    return r;
}

CalibratedStream ZeroErrorReport::apply(const CalibratedStream& stream) const
{
    CalibratedStream out = stream;
    for (Eigen::Vector3d& w : out.gyr) {
        w -= offset;
    }
    return out;
}

Eigen::Vector3d ZeroErrorReport::medianRate(const CalibratedStream& s)
{
    Eigen::Vector3d m;
    std::vector<double> axis(s.size());
    for (int a = 0; a < 3; ++a) {
        for (std::size_t i = 0; i < s.size(); ++i) {
            axis[i] = s.gyr[i][a];
        }
        const auto mid = axis.begin() + static_cast<std::ptrdiff_t>(axis.size() / 2);
        std::nth_element(axis.begin(), mid, axis.end());
        m[a] = *mid;
    }
    return m;
}

} // namespace inertialab
