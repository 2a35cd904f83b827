#pragma once

#include "core/session/NewSessionPlan.h"
#include "core/session/SessionManifest.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace inertialab {

struct NodeRecording;

/// What a recording holds, as the new-session command and dialog show it.
struct RecordingSummary {
    std::filesystem::path file;
    std::string format;     ///< the reader's name, e.g. "SHIMMER CSV"
    bool rawCounts = false; ///< ADC counts that need a calibration, not physical units
    std::string fileUnits;  ///< as the file holds them, e.g. "g, deg/s"
    double rateHz = 0.0;
    std::size_t samples = 0;
    double durationS = 0.0;

    /// `rateHz` is the session's rate, for raw counts that do not carry one.
    static RecordingSummary of(const NodeRecording& recording, double rateHz);
};

/// The session SessionCreator wrote.
struct CreatedSession {
    std::filesystem::path folder;
    SessionManifest manifest;
    std::vector<RecordingSummary> nodes; ///< in the manifest's order
    std::vector<std::string> warnings;   ///< the new session's, as opening it reports them
};

/// Makes a session folder from recordings anywhere (issue 23): reads every recording with the
/// reader registry, so that a damaged one is refused with its reader's sentence before anything
/// is written; copies or links the recordings, calibrations and videos in; writes session.json;
/// opens the result as any session is opened; and only then gives the folder its name. The
/// folder is whole or not there (NewFolder), and no source file is modified.
class SessionCreator {
public:
    /// (steps done, steps in all): one step a recording read, one a file placed.
    using Progress = std::function<void(std::size_t, std::size_t)>;

    /// Throws Error naming the file at fault (a recording, a calibration, a video, the target).
    static CreatedSession create(const NewSessionPlan& plan, const std::filesystem::path& folder,
                                 const Progress& progress = {});
};

} // namespace inertialab
