#pragma once

#include "core/pipeline/ProcessedSession.h"

#include <atomic>
#include <filesystem>
#include <memory>

namespace inertialab {

/// The workbench's open session: the pipeline's processed session (core/pipeline).
using SessionDocument = ProcessedSession;

/// Opens a session for the workbench (blocking; run it off the GUI thread): ProcessedSession::
/// open, then the synchronization report is kept in processing/sync.json for the report dialog
/// and the command line (a warning when it cannot be). Throws ProcessedSession::Cancelled.
/// `diskCache` false keeps computed results in memory only (what --bench-open's cold run needs).
std::shared_ptr<const SessionDocument> openForWorkbench(const std::filesystem::path& folder,
                                                        const Session::Progress& progress = {},
                                                        const std::atomic<bool>* cancel = nullptr,
                                                        bool diskCache = true);

} // namespace inertialab
