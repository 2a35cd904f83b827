#include "core/annotate/AnnotationProposals.h"

#include "core/analysis/RepetitionSegmenter.h"
#include "core/annotate/AnnotationVocabulary.h"
#include "core/session/Session.h"
#include "core/sync/SessionSynchronizer.h"

#include <cmath>
#include <cstdio>

namespace inertialab {

std::vector<Annotation> AnnotationProposals::repetitions(const Session& session,
                                                         const SynchronizedSession& synced,
                                                         const std::string& author)
{
    std::vector<const std::vector<Eigen::Vector3d>*> gyr;
    for (const SynchronizedNode& n : synced.nodes) {
        gyr.push_back(&n.stream.gyr);
    }
    const double rate = synced.report.rateHz;
    const ManifestProtocol& protocol = session.manifest().protocol;
    const bool oneSequence = protocol.adl && *protocol.adl == 10;
    const auto reps = RepetitionSegmenter::propose(
        gyr, rate, oneSequence ? std::nullopt : std::optional<int>(protocol.repetitions));
    auto at = [&](std::size_t i) {
        return static_cast<TimeNs>(std::llround(static_cast<double>(i) * 1e9 / rate));
    };
    const std::string now = utcNowIso8601();
    std::vector<Annotation> out;
    for (std::size_t k = 0; k < reps.size(); ++k) {
        Annotation a;
        a.tier = kRepetitionTier;
        a.label = protocol.adl ? "ADL " + std::to_string(*protocol.adl) : "note";
        a.begin = at(reps[k].begin);
        a.end = at(reps[k].end);
        a.text = "repetition " + std::to_string(k + 1) + " of " + std::to_string(reps.size()) +
                 ", between rests";
        a.author = author;
        a.created = a.modified = now;
        out.push_back(std::move(a));
    }
    return out;
}

std::vector<Annotation> AnnotationProposals::nearFalls(const SessionNearFalls::Result& found,
                                                       const std::string& author)
{
    const std::string now = utcNowIso8601();
    std::vector<Annotation> out;
    for (const SessionNearFalls::Found& f : found.candidates) {
        Annotation a;
        a.tier = kNearFallTier;
        a.label = f.candidate.kind == NearFallDetector::Kind::Fall
                      ? AnnotationVocabulary::kFall
                      : AnnotationVocabulary::kNearFall;
        a.begin = f.range.begin;
        a.end = f.range.end;
        char score[32];
        std::snprintf(score, sizeof score, "score %.2f. ", f.candidate.score);
        a.text = score + f.candidate.reason;
        a.author = author;
        a.created = a.modified = now;
        out.push_back(std::move(a));
    }
    return out;
}

} // namespace inertialab
