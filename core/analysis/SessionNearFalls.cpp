#include "core/analysis/SessionNearFalls.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/session/AdlProtocol.h"
#include "core/session/Session.h"
#include "core/simulate/GroundTruth.h"
#include "core/sync/SessionSynchronizer.h"

#include <cmath>

namespace inertialab {
namespace {

/// The node that drives `segment` (the trunk's is the back's or the sternum's).
const SynchronizedNode* nodeOn(const Session& session, const SynchronizedSession& synced,
                               Segment segment)
{
    for (const ManifestNode& m : session.manifest().nodes) {
        if (NodePlacement::segmentOf(m.location) != segment) {
            continue;
        }
        for (const SynchronizedNode& n : synced.nodes) {
            if (n.id == m.id) {
                return &n;
            }
        }
    }
    return nullptr;
}

bool overlaps(const TimeRange& a, const TimeRange& b)
{
    return a.begin <= b.end && b.begin <= a.end;
}

} // namespace

SessionNearFalls::Result SessionNearFalls::find(const Session& session,
                                                const SynchronizedSession& synced,
                                                const NearFallDetector::Params& params)
{
    const SynchronizedNode* trunk = nodeOn(session, synced, Segment::Trunk);
    if (trunk == nullptr) {
        throw Error("near-falls are found from the trunk: the back or sternum node (and the "
                    "waist, thighs and calves where there are); this session has neither.");
    }
    NearFallDetector::Inputs in;
    in.trunk = &trunk->stream;
    if (const SynchronizedNode* waist = nodeOn(session, synced, Segment::Pelvis)) {
        in.waist = &waist->stream;
    }
    for (Segment s : {Segment::RightThigh, Segment::LeftThigh}) {
        if (const SynchronizedNode* node = nodeOn(session, synced, s)) {
            in.thighs.push_back(&node->stream);
        }
    }
    for (Segment s : {Segment::RightCalf, Segment::LeftCalf}) {
        if (const SynchronizedNode* node = nodeOn(session, synced, s)) {
            in.calves.push_back(&node->stream);
        }
    }
    const double rate = synced.report.rateHz;
    const NearFallDetector::Result r = NearFallDetector::detect(in, rate, params);
    auto at = [&](std::size_t i) {
        return static_cast<TimeNs>(std::llround(static_cast<double>(i) * 1e9 / rate));
    };
    Result out;
    out.baseline = r.baseline;
    out.durationS = static_cast<double>(trunk->stream.size()) / rate;
    for (const NearFallDetector::Candidate& c : r.candidates) {
        out.candidates.push_back({{at(c.begin), at(c.end)}, at(c.peak), c});
    }
    return out;
}

std::vector<SessionNearFalls::TruthEvent>
SessionNearFalls::eventsIn(const std::filesystem::path& sessionFolder,
                           const SynchronizedSession& synced)
{
    const GroundTruth truth = GroundTruth::load(sessionFolder);
    const TimeNs origin = synced.report.commonBeginTime();
    const std::string nearFall = std::string(AdlProtocol::kNearFallPrefix) + ":";
    const std::string fall = std::string(AdlProtocol::kFallPrefix) + ":";
    std::vector<TruthEvent> out;
    std::string inside; // the prefix of the run we are in, "" outside events
    for (const GroundTruthPhase& p : truth.phases()) {
        std::string prefix;
        for (const std::string& candidate : {nearFall, fall}) {
            if (p.label.rfind(candidate, 0) == 0) {
                prefix = candidate;
            }
        }
        const TimeNs b = static_cast<TimeNs>(std::llround(p.beginS * 1e9)) - origin;
        const TimeNs e = static_cast<TimeNs>(std::llround(p.endS * 1e9)) - origin;
        if (!prefix.empty() && prefix == inside) {
            out.back().range.end = e;
        } else if (!prefix.empty()) {
            TruthEvent ev;
            ev.range = {b, e};
            ev.kind =
                prefix == fall ? NearFallDetector::Kind::Fall : NearFallDetector::Kind::NearFall;
            // "near-fall: trip: loss of balance" -> "trip"; older sessions name no kind.
            const std::string rest = p.label.substr(prefix.size());
            const std::size_t colon = rest.find(':');
            if (colon != std::string::npos) {
                ev.how =
                    rest.substr(rest.find_first_not_of(' '), colon - rest.find_first_not_of(' '));
            }
            out.push_back(ev);
        }
        inside = prefix;
    }
    return out;
}

std::vector<TimeRange> SessionNearFalls::truthIn(const std::filesystem::path& sessionFolder,
                                                 const SynchronizedSession& synced)
{
    std::vector<TimeRange> out;
    for (const TruthEvent& e : eventsIn(sessionFolder, synced)) {
        if (e.kind == NearFallDetector::Kind::NearFall) {
            out.push_back(e.range);
        }
    }
    return out;
}

SessionNearFalls::Score SessionNearFalls::score(const Result& result,
                                                const std::vector<TruthEvent>& truth)
{
    using Kind = NearFallDetector::Kind;
    Score s;
    s.hours = result.durationS / 3600.0;
    for (const TruthEvent& t : truth) {
        bool same = false;
        bool other = false;
        for (const Found& f : result.candidates) {
            if (overlaps(f.range, t.range)) {
                (f.candidate.kind == t.kind ? same : other) = true;
            }
        }
        if (t.kind == Kind::NearFall) {
            ++s.truths;
            s.found += same ? 1 : 0;
            s.foundAsFalls += !same && other ? 1 : 0;
        } else {
            ++s.falls;
            s.fallsFound += same ? 1 : 0;
            s.fallsAsNearFalls += !same && other ? 1 : 0;
        }
    }
    for (const Found& f : result.candidates) {
        bool matched = false;
        for (const TruthEvent& t : truth) {
            matched = matched || overlaps(f.range, t.range);
        }
        s.falseCandidates += matched ? 0 : 1;
    }
    return s;
}

SessionNearFalls::Score SessionNearFalls::score(const Result& result,
                                                const std::vector<TimeRange>& nearFalls)
{
    std::vector<TruthEvent> events;
    events.reserve(nearFalls.size());
    for (const TimeRange& r : nearFalls) {
        events.push_back({r, NearFallDetector::Kind::NearFall, {}});
    }
    return score(result, events);
}

} // namespace inertialab
