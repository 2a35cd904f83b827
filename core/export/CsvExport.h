#pragma once

#include "core/body/SessionPose.h"
#include "core/pipeline/ProcessedSession.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace inertialab {

/// What a data export holds (docs/exports.md).
enum class ExportWhat {
    Signals,      ///< calibrated, synchronized acceleration and angular rate per node
    Orientations, ///< each segment's orientation, segment to earth
    JointAngles,  ///< the clinical angles whose segments both have nodes
    Positions,    ///< each segment's proximal joint, earth frame
};

/// "signals", "orientations", "joint-angles", "positions".
std::string_view toKey(ExportWhat what);
std::optional<ExportWhat> exportWhatFromKey(std::string_view key);

struct CsvExportOptions {
    ExportWhat what = ExportWhat::JointAngles;
    /// Session seconds [begin, end]; the whole synchronized range when empty.
    std::optional<std::pair<double, double>> rangeS;
    /// Written first, each as a "# " comment line: where the data came from.
    std::vector<std::string> provenance;
};

/// A result of a session as one CSV table: a time column in seconds from the session's start,
/// then one column a quantity with its unit in its name (`right_knee_flexion_deg`). Comment
/// lines starting with '#' come first (pandas: comment='#'; R: comment.char='#').
class CsvExport {
public:
    /// The table's text. `pose` is needed for all but the signals. Throws Error with a sentence
    /// when the session cannot give it (not synchronized, no tracked angle, a range outside).
    static std::string text(const ProcessedSession& session, const SessionPose* pose,
                            const CsvExportOptions& options);
};

} // namespace inertialab
