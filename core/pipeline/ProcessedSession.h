#pragma once

#include "core/analysis/RecordingInspection.h"
#include "core/body/SessionPose.h"
#include "core/io/CalibratedStream.h"
#include "core/pipeline/ResultCache.h"
#include "core/session/Session.h"
#include "core/sync/SessionSynchronizer.h"
#include "core/sync/SyncReport.h"

#include <atomic>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// A session ready for analysis, the one door every consumer (the workbench, every command,
/// the tests) comes in by: read, every node calibrated once and inspected, then synchronized
/// and zero-compensated (thesis 6.1). Opening writes nothing. When synchronization fails the
/// session still opens: each node stays on its own clock, `syncError` says why, and
/// requireSynced() throws that error for the consumers that cannot do without.
struct ProcessedSession {
    Session session;
    /// Unsynchronized streams, same order as session.nodes(); empty once `synced` holds them.
    std::vector<CalibratedStream> calibrated;
    std::vector<RecordingInspection> inspections;
    TimeRange range; ///< the common range when synchronized, else the union of the nodes'
    std::optional<SyncReport> sync;
    /// The synchronized streams (the orientation and body steps need them); null when
    /// synchronization failed.
    std::shared_ptr<const SynchronizedSession> synced;
    std::string syncError;
    /// The session's warnings and "synchronization: ..." for each of the report's.
    std::vector<std::string> warnings;
    std::exception_ptr syncFailure; ///< the synchronization's error, for requireSynced()
    /// What has been computed for this session (shared by its copies and the threads that use
    /// it); on disk in processing/cache/ unless opened with OpenOptions::diskCache false.
    std::shared_ptr<ResultCache> cache;
    /// A digest of the synchronized streams and their rate: every result computed from them
    /// is keyed by it (empty when not synchronized).
    std::string inputDigest;

    /// Node `i`'s calibrated stream on the session time base (synchronized when it could be).
    const CalibratedStream& stream(std::size_t i) const
    {
        return synced ? synced->nodes[i].stream : calibrated[i];
    }
    std::size_t nodeCount() const { return session.nodes().size(); }
    /// The synchronized session; rethrows the synchronization's error when there is none.
    const SynchronizedSession& requireSynced() const;

    /// The body for `options` (SessionPose::run), from the cache when it holds it: the whole
    /// pose from memory, else the node orientations from memory or disk and only the body
    /// step. What is computed is kept. `from` says where the orientations came from.
    /// Throws what requireSynced() and SessionPose::run() throw.
    std::shared_ptr<const SessionPose> pose(const SessionPoseOptions& options,
                                            ResultCache::From* from = nullptr) const;
    /// The keys results are stored under (docs/cache.md).
    std::string orientationKey(const std::string& estimator) const;
    static std::string poseKey(const SessionPoseOptions& options);

    /// Thrown by open() when `cancel` was set.
    struct Cancelled {};

    /// Opens and prepares a session (blocking). `cancel`, when set, stops it after the node
    /// being read or between the steps (throws Cancelled). Errors reading the session (a
    /// missing or malformed file) are thrown; a failed synchronization is not.
    /// `diskCache` false keeps computed results in memory only.
    static ProcessedSession open(const std::filesystem::path& folder, const SyncParams& params,
                                 const Session::Progress& progress = {},
                                 const std::atomic<bool>* cancel = nullptr, bool diskCache = true);
    static ProcessedSession open(const std::filesystem::path& folder)
    {
        return open(folder, SyncParams{});
    }
};

} // namespace inertialab
