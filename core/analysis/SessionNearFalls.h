#pragma once

#include "core/Time.h"
#include "core/analysis/NearFallDetector.h"

#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

class Session;
struct SynchronizedSession;

/// Near-fall and fall candidates of a synchronized session on the workbench's timeline, and how
/// they compare with a simulated session's ground truth (its "near-fall: ..." and "fall: ..."
/// phases).
class SessionNearFalls {
public:
    struct Found {
        TimeRange range; ///< timeline ns
        TimeNs peak = 0;
        NearFallDetector::Candidate candidate;
    };
    struct Result {
        NearFallDetector::Baseline baseline;
        std::vector<Found> candidates;
        double durationS = 0.0; ///< of the synchronized recording
    };

    /// Reads the back node (the trunk), and the waist, thighs and calves where the session has
    /// them. Throws Error when the session has no back node.
    static Result find(const Session& session, const SynchronizedSession& synced,
                       const NearFallDetector::Params& params = {});

    /// One event of the ground truth: a run of consecutive "near-fall: ..." or "fall: ..."
    /// phases, on the timeline (session time minus the synchronized recording's begin).
    struct TruthEvent {
        TimeRange range;
        NearFallDetector::Kind kind = NearFallDetector::Kind::NearFall;
        std::string how; ///< "trip", "slip", "misstep", "lateral" ("" in older sessions)
    };
    static std::vector<TruthEvent> eventsIn(const std::filesystem::path& sessionFolder,
                                            const SynchronizedSession& synced);
    /// The near-falls of eventsIn.
    static std::vector<TimeRange> truthIn(const std::filesystem::path& sessionFolder,
                                          const SynchronizedSession& synced);

    struct Score {
        std::size_t truths = 0;           ///< near-falls in the ground truth
        std::size_t found = 0;            ///< of them, overlapped by a near-fall candidate
        std::size_t foundAsFalls = 0;     ///< ... overlapped only by a fall candidate
        std::size_t falls = 0;            ///< falls in the ground truth
        std::size_t fallsFound = 0;       ///< of them, overlapped by a fall candidate
        std::size_t fallsAsNearFalls = 0; ///< ... overlapped only by a near-fall candidate
        std::size_t falseCandidates = 0;  ///< candidates overlapping no event
        double hours = 0.0;
        double recall() const { return truths > 0 ? double(found) / double(truths) : 1.0; }
        double fallRecall() const { return falls > 0 ? double(fallsFound) / double(falls) : 1.0; }
        double falsePerHour() const { return hours > 0 ? double(falseCandidates) / hours : 0.0; }
    };
    static Score score(const Result& result, const std::vector<TruthEvent>& truth);
    /// Near-falls only (every range a near-fall).
    static Score score(const Result& result, const std::vector<TimeRange>& nearFalls);
};

} // namespace inertialab
