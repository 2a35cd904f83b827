#include "core/analysis/SessionNearFalls.h"

#include "core/Error.h"
#include "core/io/GroundTruth.h"
#include "core/session/Session.h"
#include "core/simulate/AdlLibrary.h"
#include "core/sync/SessionSynchronizer.h"

#include <cmath>

namespace inertialab {
namespace {

const SynchronizedNode* nodeAt(const Session& session, const SynchronizedSession& synced,
                               BodyLocation location)
{
    for (const ManifestNode& m : session.manifest().nodes) {
        if (m.location != location) {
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
    const SynchronizedNode* trunk = nodeAt(session, synced, BodyLocation::Back);
    const SynchronizedNode* waist = nodeAt(session, synced, BodyLocation::Waist);
    if (trunk == nullptr || waist == nullptr) {
        throw Error("near-falls are found from the back and the waist nodes; this session has " +
                    std::string(trunk == nullptr ? "no back node." : "no waist node."));
    }
    const double rate = synced.report.rateHz;
    const NearFallDetector::Result r =
        NearFallDetector::detect(trunk->stream, waist->stream, rate, params);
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

std::vector<TimeRange> SessionNearFalls::truthIn(const std::filesystem::path& sessionFolder,
                                                 const SynchronizedSession& synced)
{
    const GroundTruth truth = GroundTruth::load(sessionFolder);
    const TimeNs origin = synced.report.commonBeginTime();
    const std::string prefix = AdlLibrary::kNearFallPhasePrefix;
    std::vector<TimeRange> out;
    bool inside = false;
    for (const GroundTruthPhase& p : truth.phases()) {
        const bool nearFall = p.label.rfind(prefix, 0) == 0;
        const TimeNs b = static_cast<TimeNs>(std::llround(p.beginS * 1e9)) - origin;
        const TimeNs e = static_cast<TimeNs>(std::llround(p.endS * 1e9)) - origin;
        if (nearFall && inside) {
            out.back().end = e;
        } else if (nearFall) {
            out.push_back({b, e});
        }
        inside = nearFall;
    }
    return out;
}

SessionNearFalls::Score SessionNearFalls::score(const Result& result,
                                                const std::vector<TimeRange>& truth)
{
    Score s;
    s.truths = truth.size();
    s.hours = result.durationS / 3600.0;
    for (const TimeRange& t : truth) {
        for (const Found& f : result.candidates) {
            if (overlaps(f.range, t)) {
                ++s.found;
                break;
            }
        }
    }
    for (const Found& f : result.candidates) {
        bool matched = false;
        for (const TimeRange& t : truth) {
            matched = matched || overlaps(f.range, t);
        }
        s.falseCandidates += matched ? 0 : 1;
    }
    return s;
}

} // namespace inertialab
