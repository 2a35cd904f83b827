#pragma once

#include "core/analysis/RecordingInspection.h"
#include "core/io/CalibratedStream.h"
#include "core/session/Session.h"
#include "core/sync/SessionSynchronizer.h"
#include "core/sync/SyncReport.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// An open session as the GUI holds it: the read-only session, and per node its calibrated
/// stream and inspection, computed once when the session is loaded. The streams are
/// synchronized and zero-compensated (thesis 6.1) when that succeeds; otherwise each node stays
/// on its own clock and syncError says why.
struct SessionDocument {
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
    std::vector<std::string> warnings; ///< the session's, and anything loading added

    /// Node `i`'s calibrated stream on the session time base (synchronized when it could be).
    const CalibratedStream& stream(std::size_t i) const
    {
        return synced ? synced->nodes[i].stream : calibrated[i];
    }
    std::size_t nodeCount() const { return session.nodes().size(); }

    /// Thrown by load() when `cancel` was set.
    struct Cancelled {};

    /// Opens and prepares a session (blocking; run it off the GUI thread). `cancel`, when set,
    /// stops it after the node being read or between the steps (throws Cancelled).
    static std::shared_ptr<const SessionDocument> load(const std::filesystem::path& folder,
                                                       const Session::Progress& progress = {},
                                                       const std::atomic<bool>* cancel = nullptr);
};

} // namespace inertialab
