#pragma once

#include "core/analysis/RecordingInspection.h"
#include "core/io/CalibratedStream.h"
#include "core/session/Session.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace inertialab {

/// An open session as the GUI holds it: the read-only session, and per node its calibrated
/// stream and inspection, computed once when the session is loaded.
struct SessionDocument {
    Session session;
    std::vector<CalibratedStream> calibrated; ///< same order as session.nodes()
    std::vector<RecordingInspection> inspections;
    TimeRange range; ///< union of all nodes' time spans

    /// Opens and prepares a session (blocking; run it off the GUI thread).
    static std::shared_ptr<const SessionDocument> load(const std::filesystem::path& folder,
                                                       const Session::Progress& progress = {});
};

} // namespace inertialab
