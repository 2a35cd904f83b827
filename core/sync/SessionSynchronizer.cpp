#include "core/sync/SessionSynchronizer.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/calibration/StreamCalibrator.h"
#include "core/session/Session.h"
#include "core/sync/RateConverter.h"
#include "core/sync/SlotGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <numbers>
#include <set>
#include <sstream>

namespace inertialab {
namespace {

/// The longest run of missing samples bridged by interpolation (docs/session-format.md): a
/// node off for a battery change; longer is not a dropout but two recordings or a reset clock.
constexpr TimeNs kMaxBridgedGapNs = 3'600'000'000'000;

constexpr double kWrapTicks = 65536.0;       ///< the 16-bit counter's period, ticks
constexpr std::size_t kCandidateEvents = 10; ///< early motion starts that propose alignments

/// One node while it is being synchronized.
struct NodeWork {
    SlotGrid grid;
    std::vector<double> s; ///< |gx| + |gy| + |gz| per slot, deg/s
    std::vector<MotionOnset> events;
    std::int64_t delay = 0; ///< slots from the reference's first sample to this node's
};

/// How well a delay lines a node's motion starts up with the reference's.
struct Alignment {
    std::int64_t delay = 0;
    std::size_t matched = 0;  ///< reference starts with a node start within the tolerance
    std::size_t compared = 0; ///< starts of the node with fewer of them, while both recorded
    double residual = 0.0;    ///< sum of |offset| of the matched starts, samples
    std::vector<std::pair<std::size_t, std::size_t>> pairs; ///< (reference, node) samples
    bool firstStartsPair = false; ///< the two first starts are matched with each other
};

Alignment align(const NodeWork& ref, const NodeWork& node, std::int64_t delay, std::int64_t tol)
{
    Alignment a;
    a.delay = delay;
    const auto nodeLen = static_cast<std::int64_t>(node.s.size());
    const auto refLen = static_cast<std::int64_t>(ref.s.size());
    std::size_t refIn = 0;
    std::size_t nodeIn = 0;
    for (const MotionOnset& m : ref.events) {
        const auto t = static_cast<std::int64_t>(m.sample);
        if (t < delay || t >= delay + nodeLen) {
            continue;
        }
        ++refIn;
        // The node's start nearest to t, on the reference's sample grid.
        const auto it = std::lower_bound(node.events.begin(), node.events.end(), t - delay,
                                         [](const MotionOnset& e, std::int64_t v) {
                                             return static_cast<std::int64_t>(e.sample) < v;
                                         });
        std::int64_t best = tol + 1;
        std::size_t bestSample = 0;
        for (auto c : {it, it == node.events.begin() ? it : it - 1}) {
            if (c == node.events.end()) {
                continue;
            }
            const std::int64_t off = static_cast<std::int64_t>(c->sample) + delay - t;
            if (std::abs(off) < std::abs(best)) {
                best = off;
                bestSample = c->sample;
            }
        }
        if (std::abs(best) <= tol) {
            a.firstStartsPair = a.firstStartsPair || (m.sample == ref.events.front().sample &&
                                                      bestSample == node.events.front().sample);
            ++a.matched;
            a.residual += static_cast<double>(std::abs(best));
            a.pairs.emplace_back(m.sample, bestSample);
        }
    }
    for (const MotionOnset& n : node.events) {
        const std::int64_t t = static_cast<std::int64_t>(n.sample) + delay;
        nodeIn += t >= 0 && t < refLen ? 1 : 0;
    }
    // Of the node with fewer: a segment may start more often than another (an arm fidgets,
    // the pelvis stays quiet in straight walking while the thighs never stop), so the busier
    // node's extra starts are no evidence against the recording; the offsets' spread is.
    a.compared = std::min(refIn, nodeIn);
    return a;
}

/// On equally many matched starts: whether `a`'s pairs lie clearly closer than `b`'s (by more
/// than a quarter of the match tolerance per pair on average, so noise in late-detected starts
/// does not decide).
bool clearlyCloser(const Alignment& a, const Alignment& b, std::int64_t tol)
{
    return a.matched == b.matched && a.matched > 0 &&
           b.residual - a.residual >
               0.25 * static_cast<double>(tol) * static_cast<double>(a.matched);
}

/// More matched starts wins; on a tie, the alignment whose pairs lie clearly closer
/// (clearlyCloser), then the one that pairs the first starts (the thesis's premise: the first
/// movement after the still lead-in is the same for every node), then the smaller summed
/// offset. Closeness comes before the first starts because a node can have a start the
/// reference lacks: a segment that moves while the waist stays still (arms and legs settling
/// into a posture) has a first start the waist does not, and pairing those two firsts puts it
/// a wrap off.
bool better(const Alignment& a, const Alignment& b, std::int64_t tol)
{
    if (a.matched != b.matched) {
        return a.matched > b.matched;
    }
    if (clearlyCloser(a, b, tol)) {
        return true;
    }
    if (clearlyCloser(b, a, tol)) {
        return false;
    }
    if (a.firstStartsPair != b.firstStartsPair) {
        return a.firstStartsPair;
    }
    return a.residual < b.residual;
}

/// Pearson correlation of s around a reference start with the node's, the node shifted by
/// `shift` samples (node sample = reference sample - delay + shift).
double correlationAt(const NodeWork& ref, const NodeWork& node, std::int64_t refSample,
                     std::int64_t nodeSample, std::int64_t before, std::int64_t after)
{
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    double n = 0;
    for (std::int64_t k = -before; k < after; ++k) {
        const std::int64_t i = refSample + k;
        const std::int64_t j = nodeSample + k;
        if (i < 0 || j < 0 || i >= static_cast<std::int64_t>(ref.s.size()) ||
            j >= static_cast<std::int64_t>(node.s.size())) {
            continue;
        }
        const double x = ref.s[static_cast<std::size_t>(i)];
        const double y = node.s[static_cast<std::size_t>(j)];
        sx += x;
        sy += y;
        sxx += x * x;
        syy += y * y;
        sxy += x * y;
        n += 1;
    }
    if (n < 2) {
        return 0.0;
    }
    const double cov = sxy - sx * sy / n;
    const double vx = sxx - sx * sx / n;
    const double vy = syy - sy * sy / n;
    return vx > 0 && vy > 0 ? cov / std::sqrt(vx * vy) : 0.0;
}

/// The node's lag (samples, sub-sample by a parabola through the peak) at one matched start
/// that maximizes the correlation of s, within +-maxLag.
std::optional<double> lagAt(const NodeWork& ref, const NodeWork& node, std::int64_t refSample,
                            std::int64_t delay, std::int64_t centre, std::int64_t maxLag,
                            std::int64_t before, std::int64_t after)
{
    std::vector<double> c(static_cast<std::size_t>(2 * maxLag + 1));
    for (std::int64_t l = -maxLag; l <= maxLag; ++l) {
        c[static_cast<std::size_t>(l + maxLag)] =
            correlationAt(ref, node, refSample, refSample - delay + centre + l, before, after);
    }
    const auto peak = std::max_element(c.begin(), c.end());
    const auto i = peak - c.begin();
    if (*peak < 0.5 || i == 0 || i + 1 == static_cast<std::ptrdiff_t>(c.size())) {
        return std::nullopt; // weak or at the edge of the search: no reliable lag
    }
    const double y0 = c[static_cast<std::size_t>(i - 1)];
    const double y1 = *peak;
    const double y2 = c[static_cast<std::size_t>(i + 1)];
    const double denom = y0 - 2 * y1 + y2;
    const double frac = denom < 0 ? 0.5 * (y0 - y2) / denom : 0.0;
    return static_cast<double>(centre + i - maxLag) + frac;
}

/// s = |gx| + |gy| + |gz| (deg/s) after removing each axis's median over the recording: a
/// first guess of the zero error, so that a node left on factory calibration (zero levels off
/// by a few deg/s) does not look as if it moved all the time. Sessions are mostly at rest, and
/// movement swings both ways, so the median is close to the resting rate.
std::vector<double> restRateSum(const CalibratedStream& stream)
{
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    const Eigen::Vector3d median = ZeroErrorReport::medianRate(stream);
    std::vector<double> s(stream.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i] = (stream.gyr[i] - median).cwiseAbs().sum() * kDegPerRad;
    }
    return s;
}

/// The typical time between samples, ns (0 for fewer than two samples).
double medianStepNs(const CalibratedStream& stream)
{
    if (stream.size() < 2) {
        return 0.0;
    }
    // A strided sample of the steps is plenty and keeps a day of data cheap.
    const std::size_t stride = std::max<std::size_t>(1, stream.size() / 100'000);
    std::vector<TimeNs> steps;
    for (std::size_t i = 1; i < stream.size(); i += stride) {
        steps.push_back(stream.time[i] - stream.time[i - 1]);
    }
    const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), mid, steps.end());
    return static_cast<double>(*mid);
}

std::string seconds(double s)
{
    std::ostringstream o;
    o.precision(2);
    o << std::fixed << s << " s";
    return o.str();
}

/// The grid resampled so that slot t of the result holds the node's value at its own slot
/// t + rate x (t - anchor): a clock `rate` fast is stretched back onto the reference's.
void resample(SlotGrid& g, double rate, double anchor)
{
    const std::size_t n = g.stream.size();
    const auto last = static_cast<double>(n - 1);
    CalibratedStream out;
    std::vector<std::uint8_t> bridged;
    out.reserve(n);
    bridged.reserve(n);
    for (std::size_t t = 0;; ++t) {
        const double src = static_cast<double>(t) + rate * (static_cast<double>(t) - anchor);
        if (src > last) {
            break;
        }
        const double c = std::max(0.0, src);
        const auto i = static_cast<std::size_t>(c);
        const std::size_t j = std::min(i + 1, n - 1);
        const double u = c - static_cast<double>(i);
        out.time.push_back(0); // set below
        out.acc.emplace_back((1 - u) * g.stream.acc[i] + u * g.stream.acc[j]);
        out.gyr.emplace_back((1 - u) * g.stream.gyr[i] + u * g.stream.gyr[j]);
        bridged.push_back(g.bridged[i] | g.bridged[j]);
    }
    const auto periodNs = static_cast<double>(g.stream.time.size() > 1 ? g.stream.time[1] : 0);
    for (std::size_t t = 0; t < out.size(); ++t) {
        out.time[t] = std::llround(static_cast<double>(t) * periodNs);
    }
    g.stream = std::move(out);
    g.bridged = std::move(bridged);
}

/// One clock for every node: the delay is the difference of the first samples' time stamps.
/// The motion starts only cross-check it: a warning when they lie far from the reference's.
void alignBySharedClock(const NodeWork& ref, NodeWork& node, std::int64_t refStartNs,
                        std::int64_t nodeStartNs, std::int64_t tol, NodeSyncReport& r,
                        double rateHz, double checkS)
{
    node.delay = static_cast<std::int64_t>(
        std::llround(static_cast<double>(nodeStartNs - refStartNs) * rateHz / 1e9));
    r.method = SyncMethod::SharedClock;
    r.confidence = 1.0;
    if (ref.events.empty() || node.events.empty()) {
        return;
    }
    // Twice the matching tolerance: a clock that is wrong by a second should still be seen.
    const Alignment a = align(ref, node, node.delay, 2 * tol);
    r.eventsMatched = a.matched;
    r.eventsCompared = a.compared;
    if (a.compared == 0) {
        return;
    }
    if (a.matched == 0) {
        r.warnings.push_back("by the shared clock none of its " + std::to_string(a.compared) +
                             " motion starts lies within " +
                             seconds(2.0 * static_cast<double>(tol) / rateHz) +
                             " of the reference's; the clock is kept. Check the plots.");
        return;
    }
    std::vector<std::int64_t> offsets;
    for (const auto& [m, n] : a.pairs) {
        offsets.push_back(static_cast<std::int64_t>(n) + node.delay - static_cast<std::int64_t>(m));
    }
    std::nth_element(offsets.begin(),
                     offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2),
                     offsets.end());
    const double medianS = static_cast<double>(offsets[offsets.size() / 2]) / rateHz;
    if (std::abs(medianS) > checkS) {
        r.warnings.push_back("by the shared clock its motion starts come " +
                             seconds(std::abs(medianS)) + (medianS > 0 ? " after" : " before") +
                             " the reference's (median of " + std::to_string(a.matched) +
                             "); the clock is kept. Check the plots.");
    }
}

/// A node whose aligned first motion start is over half a counter wrap from the reference's.
struct FarFirstStart {
    std::size_t node;
    double apartS;       ///< the reference's first start minus the node's, after alignment
    std::size_t warning; ///< index of the node's warning about it
};

/// When most other nodes' first motion starts lie alike far from the reference's (within
/// 0.5 s of one another), the reference is the odd one out: it most likely lost whole counter
/// wraps of samples, which its 16-bit time stamps cannot show. Then one warning on the
/// reference says so, instead of one on each other node blaming that node.
void blameTheReferenceForAlikeFarStarts(const std::vector<FarFirstStart>& far,
                                        const std::vector<SyncInput>& inputs, std::size_t refIndex,
                                        SyncReport& report)
{
    const std::size_t others = inputs.size() - 1;
    if (far.size() < 2 || 2 * far.size() <= others) {
        return;
    }
    std::vector<double> apart(far.size());
    std::transform(far.begin(), far.end(), apart.begin(),
                   [](const FarFirstStart& f) { return f.apartS; });
    std::sort(apart.begin(), apart.end());
    const double median = apart[apart.size() / 2];
    constexpr double kAlikeS = 0.5;
    if (apart.back() - apart.front() > 2 * kAlikeS || std::abs(apart.back() - median) > kAlikeS ||
        std::abs(apart.front() - median) > kAlikeS) {
        return;
    }
    for (const FarFirstStart& f : far) {
        auto& warnings = report.nodes[f.node].warnings;
        warnings.erase(warnings.begin() + static_cast<std::ptrdiff_t>(f.warning));
    }
    report.nodes[refIndex].warnings.push_back(
        "the first motion starts of " + std::to_string(far.size()) + " of the other " +
        std::to_string(others) + " nodes all lie about " + seconds(std::abs(median)) +
        " from its own, more than half the 2 s counter wrap: this node most likely lost about " +
        seconds(std::abs(median)) +
        " of samples, whole counter wraps that its time stamps cannot show. Each node is aligned "
        "by its motion starts instead; check it in the plots.");
}

} // namespace

std::vector<SyncInput> SessionSynchronizer::inputsOf(const Session& session)
{
    std::vector<CalibratedStream> calibrated;
    calibrated.reserve(session.nodes().size());
    for (const SessionNode& n : session.nodes()) {
        calibrated.push_back(StreamCalibrator::apply(n.recording, n.calibration));
    }
    return inputsOf(session, std::move(calibrated));
}

std::vector<SyncInput> SessionSynchronizer::inputsOf(const Session& session,
                                                     std::vector<CalibratedStream> calibrated)
{
    std::vector<SyncInput> out;
    for (std::size_t i = 0; i < session.nodes().size(); ++i) {
        const SessionNode& n = session.nodes()[i];
        SyncInput in;
        in.id = n.entry.id;
        in.location = n.entry.location;
        in.file = n.entry.dataFile;
        in.stream = i < calibrated.size() ? std::move(calibrated[i])
                                          : StreamCalibrator::apply(n.recording, n.calibration);
        if (n.recording.raw && !n.recording.raw->counter.empty()) {
            in.firstCounter = n.recording.raw->counter.front();
        }
        if (n.recording.clockStartNs != 0) {
            in.clockStartNs = n.recording.clockStartNs;
            // A wrapping clock (DOT's 32-bit us): the start nearest the first node's, since
            // the set started within minutes, not within a wrap (71.6 min) of each other.
            const std::int64_t wrap = n.recording.clockWrapNs;
            if (wrap > 0 && !out.empty() && out.front().clockStartNs) {
                const std::int64_t d = *in.clockStartNs - *out.front().clockStartNs;
                *in.clockStartNs -= wrap * static_cast<std::int64_t>(std::llround(
                                               static_cast<double>(d) / static_cast<double>(wrap)));
            }
        }
        out.push_back(std::move(in));
    }
    return out;
}

SynchronizedSession SessionSynchronizer::run(std::vector<SyncInput> inputs,
                                             const Progress& progress) const
{
    if (inputs.empty()) {
        throw SyncError("the session has no nodes to synchronize.");
    }
    const MotionOnsetDetector detector(params_.onset);
    const auto rest = static_cast<std::size_t>(std::lround(params_.restS * rateHz_));
    const auto tol = static_cast<std::int64_t>(std::lround(params_.matchToleranceS * rateHz_));
    const double periodTicks = kCounterHz / rateHz_;
    const std::size_t steps = 2 * inputs.size();
    std::size_t done = 0;
    auto tick = [&] {
        if (progress) {
            progress(++done, steps);
        }
    };

    SynchronizedSession out;
    out.report.rateHz = rateHz_;
    std::vector<NodeWork> work(inputs.size());
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const SyncInput& in = inputs[i];
        if (in.stream.size() == 0) {
            throw SyncError("the node file has no samples.", in.file);
        }
        for (std::size_t k = 1; k < in.stream.size(); ++k) {
            const TimeNs step = in.stream.time[k] - in.stream.time[k - 1];
            if (step < 0) {
                throw SyncError("the time stamps go backwards at this sample.", in.file,
                                static_cast<std::int64_t>(k), Error::Where::Sample);
            }
            // Checked before the gap is bridged: a 3-day jump took 974 MB of interpolated
            // samples, 9.5 years more than there is.
            if (step > kMaxBridgedGapNs) {
                std::ostringstream o;
                o << "the time stamps jump " << std::fixed << std::setprecision(1)
                  << static_cast<double>(step) / 3.6e12
                  << " hours ahead at this sample; gaps of up to an hour are bridged, so this "
                     "looks like two recordings in one file or a clock that was reset. Split "
                     "the file at this sample.";
                throw SyncError(o.str(), in.file, static_cast<std::int64_t>(k),
                                Error::Where::Sample);
            }
        }
        const double step = medianStepNs(in.stream);
        if (in.stream.size() > 1 && step <= 0.0) {
            throw SyncError("the time stamps do not advance from sample to sample.", in.file);
        }
        // A node at another rate (an APDM set at 128 Hz beside SHIMMER nodes at 50 Hz) is
        // brought to the session's; its counter no longer counts the session's samples.
        std::string resampled;
        if (step > 0 && std::abs(step * rateHz_ / 1e9 - 1.0) > 0.02) {
            const double fromHz = 1e9 / step;
            inputs[i].stream = RateConverter::convert(inputs[i].stream, fromHz, rateHz_);
            inputs[i].firstCounter.reset();
            std::ostringstream o;
            o << "recorded at " << std::lround(fromHz * 10.0) / 10.0
              << " Hz, resampled to the session's " << rateHz_ << " Hz"
              << (fromHz > rateHz_ ? " (low-passed at 0.4 x that rate first)" : "") << ".";
            resampled = o.str();
        }
        NodeWork& w = work[i];
        w.grid = SlotGrid::place(std::move(inputs[i].stream), rateHz_);
        inputs[i].stream = {}; // the grid holds the data now
        w.s = restRateSum(w.grid.stream);
        w.events = detector.findAll(w.s, rest);
        NodeSyncReport r;
        r.id = in.id;
        r.location = in.location;
        r.file = in.file.string();
        r.moves = !w.events.empty();
        if (r.moves) {
            // In the file's own sample numbers, as people read them (bridged slots do not
            // count).
            const std::size_t onsetSlot = w.events.front().sample;
            r.motionStartSample =
                onsetSlot -
                static_cast<std::size_t>(
                    std::count(w.grid.bridged.begin(),
                               w.grid.bridged.begin() + static_cast<std::ptrdiff_t>(onsetSlot), 1));
        }
        r.gaps = w.grid.gaps;
        r.bridgedSamples = w.grid.bridgedSamples;
        if (!resampled.empty()) {
            r.warnings.push_back(resampled);
        }
        if (!r.gaps.empty()) {
            r.warnings.push_back(std::to_string(r.gaps.size()) + " dropped run(s), " +
                                 std::to_string(r.bridgedSamples) +
                                 " sample(s) bridged by interpolation and flagged.");
        }
        if (w.grid.repeatedSamples > 0) {
            r.warnings.push_back(std::to_string(w.grid.repeatedSamples) +
                                 " sample(s) repeated a time stamp and were left out.");
        }
        out.report.nodes.push_back(std::move(r));
        tick();
    }

    // The reference: the chosen location, else a node on the same segment (a sacrum node for
    // the waist's), else the first node.
    const auto onReference = [&](const SyncInput& in) {
        return NodePlacement::segmentOf(in.location) == NodePlacement::segmentOf(params_.reference);
    };
    const auto found = std::find_if(inputs.begin(), inputs.end(), onReference);
    const bool onTheSegment = found != inputs.end();
    const std::size_t refIndex =
        onTheSegment ? static_cast<std::size_t>(found - inputs.begin()) : 0;
    const NodeWork& ref = work[refIndex];
    out.report.referenceId = inputs[refIndex].id;
    const bool anyMoves =
        std::any_of(work.begin(), work.end(), [](const NodeWork& w) { return !w.events.empty(); });
    const bool sharedClock = params_.useSharedClock &&
                             std::all_of(inputs.begin(), inputs.end(), [](const SyncInput& in) {
                                 return in.clockStartNs.has_value();
                             });
    auto neverMoves = [&](std::size_t i) {
        std::ostringstream o;
        o << "the " << toLabel(inputs[i].location)
          << " node never moves while the others do: no motion start was found"
          << " (eq 6.1: |gx| + |gy| + |gz| above H1 = " << params_.onset.h1DegS
          << " deg/s with window means above H2 = " << params_.onset.h2DegS
          << " deg/s), and its time stamps are not on a clock the others share, so it cannot "
             "be synchronized with them.";
        return SyncError(o.str(), inputs[i].file);
    };
    if (!sharedClock && anyMoves && ref.events.empty()) {
        throw neverMoves(refIndex);
    }
    if (!onTheSegment) {
        out.report.nodes[refIndex].warnings.push_back(
            "the session has no " + toLabel(params_.reference) +
            " node, so this node (the first) is the reference.");
    }
    out.report.nodes[refIndex].method = SyncMethod::Reference;
    out.report.nodes[refIndex].confidence = 1.0;
    out.report.nodes[refIndex].eventsMatched = ref.events.size();
    out.report.nodes[refIndex].eventsCompared = ref.events.size();

    std::vector<FarFirstStart> farFirstStarts;

    for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (i == refIndex) {
            continue;
        }
        NodeWork& node = work[i];
        NodeSyncReport& r = out.report.nodes[i];
        if (sharedClock) {
            alignBySharedClock(ref, node, *inputs[refIndex].clockStartNs, *inputs[i].clockStartNs,
                               tol, r, rateHz_, params_.clockCheckS);
            continue;
        }
        if (anyMoves && node.events.empty()) {
            throw neverMoves(i);
        }
        const std::size_t nRef = std::min(kCandidateEvents, ref.events.size());
        const std::size_t nNode = std::min(kCandidateEvents, node.events.size());
        bool stamps = inputs[i].firstCounter && inputs[refIndex].firstCounter;
        const double dc = stamps ? static_cast<double>(*inputs[i].firstCounter) -
                                       static_cast<double>(*inputs[refIndex].firstCounter)
                                 : 0.0;
        // Counters reset together put every node on the same slots: the counter difference is
        // a whole number of sampling periods. Otherwise the time stamps cannot be used.
        auto onSlots = [&] {
            // At rates where a wrap is not a whole number of periods (51.2 Hz: 102.4), the
            // difference is whole only for some wraps; a few either way cover every rate.
            for (int q = -10; q <= 10; ++q) {
                const double periods = (dc + kWrapTicks * q) / periodTicks;
                if (std::abs(periods - std::round(periods)) <= 0.05) {
                    return true;
                }
            }
            return false;
        };
        if (stamps && !onSlots()) {
            stamps = false;
            r.warnings.emplace_back(
                "its time stamps are not on the reference's sampling slots (were the counters "
                "reset together?), so its delay comes from the motion starts alone.");
        }
        // With time stamps a delay is dc + 65536 q ticks for a whole number of wraps q; the
        // motion starts only choose q. Without, every pairing of starts proposes a delay.
        auto delayOfWraps = [&](double q) {
            return static_cast<std::int64_t>(std::llround((dc + kWrapTicks * q) / periodTicks));
        };
        if (!anyMoves) {
            // Nobody moves (quiet standing): nothing can choose a wrap or check an alignment,
            // and nothing in the recording can be misplaced by it.
            node.delay = stamps ? delayOfWraps(std::round(-dc / kWrapTicks)) : 0;
            r.method = SyncMethod::Unverified;
            r.confidence = 0.0;
            r.warnings.emplace_back(
                stamps ? "no node moves in this recording, so its delay comes from its time "
                         "stamps alone, within the 2 s counter wrap nearest its start; nothing "
                         "can confirm it."
                       : "no node moves in this recording and it has no time stamps, so it is "
                         "aligned by its first sample; nothing can confirm it.");
            continue;
        }
        auto proposed = [&](std::size_t a, std::size_t b) {
            const double gap = static_cast<double>(ref.events[a].sample) -
                               static_cast<double>(node.events[b].sample);
            return stamps ? delayOfWraps(std::round((gap * periodTicks - dc) / kWrapTicks))
                          : static_cast<std::int64_t>(gap);
        };
        std::set<std::int64_t> candidates;
        for (std::size_t a = 0; a < nRef; ++a) {
            for (std::size_t b = 0; b < nNode; ++b) {
                candidates.insert(proposed(a, b));
            }
        }
        Alignment best;
        Alignment second;
        bool haveBest = false;
        for (const std::int64_t d : candidates) {
            Alignment a = align(ref, node, d, tol);
            if (!haveBest || better(a, best, tol)) {
                if (haveBest && (stamps || std::abs(best.delay - d) > tol)) {
                    second = best;
                }
                best = std::move(a);
                haveBest = true;
            } else if ((stamps || std::abs(a.delay - best.delay) > tol) && better(a, second, tol)) {
                second = std::move(a);
            }
        }
        r.eventsMatched = best.matched;
        r.eventsCompared = best.compared;
        // Segments of one recording set off together, or one after the other with a lag of
        // their own (up to ~0.5 s: the thighs after the pelvis), so the matched starts' offsets
        // cluster about their median; a foreign recording's starts match only here and there,
        // their offsets spread over the whole tolerance.
        double meanResidualS = 0.0;
        if (!best.pairs.empty()) {
            std::vector<std::int64_t> offsets;
            for (const auto& [m, n] : best.pairs) {
                offsets.push_back(static_cast<std::int64_t>(n) + best.delay -
                                  static_cast<std::int64_t>(m));
            }
            std::vector<std::int64_t> sorted = offsets;
            std::nth_element(sorted.begin(),
                             sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2),
                             sorted.end());
            const std::int64_t median = sorted[sorted.size() / 2];
            for (const std::int64_t o : offsets) {
                meanResidualS += static_cast<double>(std::llabs(o - median));
            }
            meanResidualS /= static_cast<double>(offsets.size()) * rateHz_;
        }
        // With two or more starts each, at least two must pair, or their spread says nothing.
        const std::size_t needed = std::min<std::size_t>(2, best.compared);
        if (best.compared == 0 || best.matched < needed ||
            static_cast<double>(best.matched) <
                params_.minMatchedFraction * static_cast<double>(best.compared) ||
            meanResidualS > params_.maxMeanOffsetS) {
            std::ostringstream o;
            o << "its motion does not match the reference node's ("
              << toLabel(inputs[refIndex].location) << ", "
              << inputs[refIndex].file.filename().string() << "): at best " << best.matched
              << " of " << best.compared << " motion starts agree within "
              << seconds(params_.matchToleranceS) << ", " << seconds(meanResidualS)
              << " from their median offset on average; it looks like a recording from another "
                 "session.";
            throw SyncError(o.str(), inputs[i].file);
        }
        // Each motion start that the chosen alignment explains and the next best does not halves
        // the doubt: one decisive start gives 0.5, three give 0.875.
        const std::size_t margin = best.matched - std::min(best.matched, second.matched);
        // A tie that closeness decided counts as one decisive start.
        const bool byCloseness = margin == 0 && clearlyCloser(best, second, tol);
        // Or the thesis's premise decided: the first movement after the still lead-in is the
        // same for every node (repeated movements at a steady pace match one period off too).
        const bool byFirstStarts = margin == 0 && !byCloseness && best.firstStartsPair &&
                                   !second.firstStartsPair && second.matched > 0;
        r.confidence =
            1.0 - std::pow(0.5, static_cast<double>(byCloseness || byFirstStarts ? 1 : margin));
        if (stamps) {
            r.method = SyncMethod::Timestamps;
            // The thesis's choice: the wrap nearest the first motion starts.
            const std::int64_t thesis = proposed(0, 0);
            if (thesis != best.delay) {
                const double apart =
                    (static_cast<double>(ref.events[0].sample) -
                     static_cast<double>(node.events[0].sample) - static_cast<double>(best.delay)) /
                    rateHz_;
                farFirstStarts.push_back({i, apart, r.warnings.size()});
                r.warnings.push_back(
                    "the first motion starts are " + seconds(std::abs(apart)) +
                    " apart, more than half the 2 s counter wrap: the wrap nearest them would be " +
                    std::to_string(thesis - best.delay) + " samples off; chosen by " +
                    std::to_string(best.matched) + " of " + std::to_string(best.compared) +
                    " motion starts instead.");
            }
        } else {
            r.method = SyncMethod::Correlation;
            // The median offset of the matched starts.
            std::vector<std::int64_t> offsets;
            for (const auto& [m, n] : best.pairs) {
                offsets.push_back(static_cast<std::int64_t>(m) - static_cast<std::int64_t>(n));
            }
            std::nth_element(offsets.begin(),
                             offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2),
                             offsets.end());
            best.delay = offsets[offsets.size() / 2];
            // Cross-correlating |w| of two different segments is biased by their own timing,
            // so by default (refinement 0) the correlation only weighs the confidence;
            // tst_session_sync measures both ways (docs/synchronization.md).
            const auto before = static_cast<std::int64_t>(rateHz_ / 5);
            const auto after = static_cast<std::int64_t>(rateHz_ / 2);
            auto correlationOf = [&](std::int64_t delay) {
                double sum = 0;
                for (const auto& [m, n] : best.pairs) {
                    sum += correlationAt(ref, node, static_cast<std::int64_t>(m),
                                         static_cast<std::int64_t>(m) - delay, before, after);
                }
                return sum;
            };
            const std::int64_t median = best.delay;
            double corr = correlationOf(median);
            for (std::int64_t l = -params_.correlationRefineSamples;
                 l <= params_.correlationRefineSamples; ++l) {
                const double c = correlationOf(median + l);
                if (c > corr) {
                    corr = c;
                    best.delay = median + l;
                }
            }
            r.confidence *= std::max(0.0, corr / static_cast<double>(best.pairs.size()));
        }
        // Refused when the motion starts do not decide (the correlation of different segments'
        // rates is weak evidence either way: it lowers the confidence but never refuses).
        const double decided =
            1.0 - std::pow(0.5, static_cast<double>(byCloseness || byFirstStarts ? 1 : margin));
        if (decided < params_.minConfidence) {
            std::ostringstream o;
            o.precision(2);
            o << std::fixed << "its alignment with the reference node ("
              << toLabel(inputs[refIndex].location) << ") is too uncertain to apply: confidence "
              << decided << ", below " << params_.minConfidence << ", because another alignment "
              << seconds(std::abs(static_cast<double>(second.delay - best.delay)) / rateHz_)
              << " away matches its motion starts as well (" << best.matched << " of "
              << best.compared << " starts).";
            throw SyncError(o.str(), inputs[i].file);
        }
        if (byCloseness) {
            r.warnings.push_back(
                "another alignment matches as many motion starts, but " +
                seconds(second.residual / static_cast<double>(second.matched) / rateHz_) +
                " apart on average against " +
                seconds(best.residual / static_cast<double>(best.matched) / rateHz_) +
                "; the closer one was chosen. Check it in the plots.");
        } else if (byFirstStarts) {
            r.warnings.push_back(
                "another alignment " +
                seconds(std::abs(static_cast<double>(second.delay - best.delay)) / rateHz_) +
                " away matches as many motion starts (movements repeated at a steady pace); this "
                "one pairs the first motion starts (thesis 6.1). Check it in the plots.");
        } else if (margin < 2) {
            r.warnings.emplace_back(
                margin == 0 ? "the alignment is ambiguous: another one matches the motion starts "
                              "as well."
                            : "only one motion start tells this alignment from the next best; "
                              "check it in the plots.");
        }
        node.delay = best.delay;

        // The clock: the lag of the matched starts drifting over the recording.
        if (best.pairs.size() >= 3) {
            constexpr std::int64_t maxLag = 3; // samples around the starts' own offset
            std::vector<std::pair<double, double>> lags;
            for (const auto& [m, n] : best.pairs) {
                // Searched around the starts' own offset, which follows the drift.
                const std::int64_t centre =
                    static_cast<std::int64_t>(n) + node.delay - static_cast<std::int64_t>(m);
                // Sub-sample from the correlation over the movement's first half second, else
                // the starts' offset itself.
                const auto l = lagAt(ref, node, static_cast<std::int64_t>(m), node.delay, centre,
                                     maxLag, static_cast<std::int64_t>(rateHz_ / 5),
                                     static_cast<std::int64_t>(rateHz_ / 2));
                lags.emplace_back(static_cast<double>(m), l.value_or(static_cast<double>(centre)));
            }
            if (lags.size() >= 3 &&
                lags.back().first - lags.front().first >= params_.minDriftSpanS * rateHz_) {
                double st = 0, sl = 0, stt = 0, stl = 0;
                for (const auto& [t, l] : lags) {
                    st += t;
                    sl += l;
                    stt += t * t;
                    stl += t * l;
                }
                const auto k = static_cast<double>(lags.size());
                const double stt0 = stt - st * st / k;
                const double slope = (stl - st * sl / k) / stt0;
                const double intercept = (sl - slope * st) / k;
                double rss = 0;
                for (const auto& [t, l] : lags) {
                    rss += (l - intercept - slope * t) * (l - intercept - slope * t);
                }
                // The lags of different segments differ by their own timing, so a drift counts
                // only when it stands well out of that scatter (4 standard errors).
                const double se = lags.size() > 2 ? std::sqrt(rss / (k - 2) / stt0) : 1.0;
                const bool significant = std::abs(slope) > 4.0 * se;
                const double drift = std::abs(slope) * static_cast<double>(node.s.size());
                if (significant) {
                    r.clockPpm = slope * 1e6;
                }
                if (significant && drift > params_.resampleAboveSamples) {
                    const auto anchor = static_cast<double>(best.pairs.front().second);
                    resample(node.grid, slope, anchor);
                    r.resampled = true;
                    r.warnings.push_back(
                        "its clock runs " + std::to_string(std::lround(slope * 1e6)) +
                        " ppm against the reference's (" + std::to_string(drift).substr(0, 4) +
                        " samples over the recording): resampled.");
                }
            }
        }
    }

    blameTheReferenceForAlikeFarStarts(farFirstStarts, inputs, refIndex, out.report);

    // Delays after the node that started first; the range every node covers.
    std::int64_t first = 0;
    for (const NodeWork& w : work) {
        first = std::min(first, w.delay);
    }
    std::int64_t begin = 0;
    std::int64_t end = INT64_MAX;
    for (std::size_t i = 0; i < work.size(); ++i) {
        NodeSyncReport& r = out.report.nodes[i];
        r.delaySamples = work[i].delay - first;
        r.delayMs = static_cast<double>(r.delaySamples) * 1000.0 / rateHz_;
        begin = std::max(begin, r.delaySamples);
        end = std::min(end, r.delaySamples + static_cast<std::int64_t>(work[i].grid.stream.size()));
    }
    if (end <= begin) {
        std::size_t last = 0;
        for (std::size_t i = 0; i < work.size(); ++i) {
            if (out.report.nodes[i].delaySamples > out.report.nodes[last].delaySamples) {
                last = i;
            }
        }
        throw SyncError("the node recordings share no time: this node started after another "
                        "had stopped.",
                        inputs[last].file);
    }
    out.report.commonBeginSample = begin;
    out.report.commonEndSample = end;

    const double periodNs = 1e9 / rateHz_;
    for (std::size_t i = 0; i < work.size(); ++i) {
        NodeSyncReport& r = out.report.nodes[i];
        SlotGrid& g = work[i].grid;
        r.zeroError = ZeroErrorReport::measure(
            g.stream, work[i].events.empty() ? g.stream.size() : work[i].events.front().sample,
            rateHz_, params_.zeroError);
        if (!r.zeroError.note.empty()) {
            r.warnings.push_back(r.zeroError.note);
        }
        // Cut to the common range and compensate in place: no second copy of a day of data.
        const auto from = static_cast<std::ptrdiff_t>(begin - r.delaySamples);
        const auto to = static_cast<std::ptrdiff_t>(end - r.delaySamples);
        SynchronizedNode s;
        s.id = inputs[i].id;
        s.stream = std::move(g.stream);
        s.bridged = std::move(g.bridged);
        auto cut = [from, to](auto& v) {
            v.erase(v.begin() + to, v.end());
            v.erase(v.begin(), v.begin() + from);
        };
        cut(s.stream.time);
        cut(s.stream.acc);
        cut(s.stream.gyr);
        cut(s.bridged);
        for (std::size_t k = 0; k < s.stream.size(); ++k) {
            s.stream.time[k] = std::llround(static_cast<double>(k) * periodNs);
            s.stream.gyr[k] -= r.zeroError.offset;
        }
        g = {};
        out.nodes.push_back(std::move(s));
        tick();
    }
    return out;
}

} // namespace inertialab
