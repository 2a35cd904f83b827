#pragma once

#include "core/io/BodyLocation.h"
#include "core/io/CsvLayout.h"
#include "core/io/SegmentLengths.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// One recording to put in a new session, and where on the body its node was.
struct NewSessionNode {
    BodyLocation location = BodyLocation::Waist;
    std::filesystem::path file;                       ///< the recording, anywhere; never modified
    std::optional<std::filesystem::path> calibration; ///< for a raw-count recording
    std::string serial;
    /// How to read a CSV recording of any logger; empty: as the reader registry decides (for
    /// a generic CSV, the layout it guesses is kept in session.json, so that the session reads
    /// the same with a later InertiaLab).
    std::optional<CsvLayout> csvLayout;
    /// The sensor in a file of several (APDM), by its id or label; empty for a file of one
    /// node. Nodes of one file share one copy of it in the session.
    std::string sensor;
};

struct NewSessionVideo {
    std::string view; ///< e.g. "front"; also the video's file name in the session
    std::filesystem::path file;
};

/// What `inertialab-cli new-session` and File > New session... make a session of
/// (SessionCreator, docs/session-format.md).
struct NewSessionPlan {
    /// How a recording gets into the session folder: a copy, or a hard link to the same bytes
    /// (no space used; the same file system only). A symbolic link would lead outside the
    /// folder, which a session refuses.
    enum class Placement { Copy, Link };

    std::string subjectId; ///< empty: the new folder's name
    SegmentLengths lengths;
    /// The rate of raw-count recordings, which do not carry it; empty: the first recording that
    /// states its rate, or the thesis's 50 Hz with a warning.
    std::optional<double> rateHz;
    std::optional<int> adl; ///< thesis ADL 1..10 when the activity is one
    std::string description;
    std::vector<NewSessionNode> nodes;
    std::vector<NewSessionVideo> videos;
    Placement placement = Placement::Copy;
};

} // namespace inertialab
