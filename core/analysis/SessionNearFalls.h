#pragma once

#include "core/Time.h"
#include "core/analysis/NearFallDetector.h"

#include <filesystem>
#include <vector>

namespace inertialab {

class Session;
struct SynchronizedSession;

/// Near-fall candidates of a synchronized session on the workbench's timeline, and how they
/// compare with a simulated session's ground truth (its "near-fall: ..." phases).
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

    /// Throws Error when the session has no back or no waist node.
    static Result find(const Session& session, const SynchronizedSession& synced,
                       const NearFallDetector::Params& params = {});

    struct Score {
        std::size_t truths = 0;          ///< near-falls in the ground truth
        std::size_t found = 0;           ///< of them, overlapped by a candidate
        std::size_t falseCandidates = 0; ///< candidates overlapping no near-fall
        double hours = 0.0;
        double recall() const { return truths > 0 ? double(found) / double(truths) : 1.0; }
        double falsePerHour() const { return hours > 0 ? double(falseCandidates) / hours : 0.0; }
    };
    /// The ground truth's near-falls (one per run of consecutive near-fall phases) on the
    /// timeline: session time minus the synchronized recording's begin.
    static std::vector<TimeRange> truthIn(const std::filesystem::path& sessionFolder,
                                          const SynchronizedSession& synced);
    static Score score(const Result& result, const std::vector<TimeRange>& truth);
};

} // namespace inertialab
