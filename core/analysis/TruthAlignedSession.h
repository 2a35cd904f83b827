#pragma once

#include "core/body/BodyPose.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/simulate/GroundTruth.h"
#include "core/session/SessionManifest.h"
#include "core/sync/SessionSynchronizer.h"

#include <filesystem>
#include <vector>

namespace inertialab {

/// A simulated session synchronized the way the workbench does it, beside its ground truth,
/// with the session time of every synchronized sample (docs/algorithms.md, "Scoring on
/// simulated sessions").
struct TruthAlignedSession {
    std::filesystem::path folder;
    SessionManifest manifest;
    GroundTruth truth;
    SynchronizedSession synced;
    /// Per node (synced order): session time of its synchronized sample 0, s. Sample j is
    /// j / rate later.
    std::vector<double> firstSampleS;
    std::vector<const GroundTruthNode*> truthNodes; ///< into `truth`, per node

    TruthAlignedSession() = default;
    // truthNodes points into truth: a copy would point into the original.
    TruthAlignedSession(const TruthAlignedSession&) = delete;
    TruthAlignedSession& operator=(const TruthAlignedSession&) = delete;
    TruthAlignedSession(TruthAlignedSession&&) = default;
    TruthAlignedSession& operator=(TruthAlignedSession&&) = default;

    /// Throws the loaders' errors, SyncError, or FormatError (naming the file) for a session
    /// without ground truth, truth at another rate, clocks that run off, a node missing from
    /// the truth, or truth that does not cover the samples.
    static TruthAlignedSession open(const std::filesystem::path& sessionFolder);
    /// The same for a session already processed (the workbench's truth ghost): nothing is read
    /// or synchronized again but the ground truth.
    static TruthAlignedSession of(const ProcessedSession& processed);

    double rateHz() const { return synced.report.rateHz; }
    double timeOf(std::size_t node, std::size_t sample) const
    {
        return firstSampleS[node] + static_cast<double>(sample) / rateHz();
    }
    /// The true segment orientations at synchronized sample `frame` (every node's sample of
    /// that index was taken at the same time); the root is left at the origin.
    BodyPose truthPoseAt(std::size_t frame) const;
};

} // namespace inertialab
