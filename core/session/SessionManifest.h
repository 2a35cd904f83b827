#pragma once

#include "core/Time.h"
#include "core/io/BodyLocation.h"
#include "core/io/CsvLayout.h"
#include "core/io/SegmentLengths.h"

#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace inertialab {

/// One node as the manifest names it. Paths are relative to the session folder.
struct ManifestNode {
    int id = 0;         ///< unique within the session; the thesis uses sensor numbers #1..#10
    std::string serial; ///< hardware serial, for people and calibration bookkeeping
    BodyLocation location = BodyLocation::Waist;
    std::filesystem::path dataFile;
    /// The sensor in a data file of several (APDM: its id under /Sensors); empty for a file of
    /// one node.
    std::string sensor;
    std::optional<std::filesystem::path> calibrationFile;
    /// How to read a generic CSV recording (`"csv"`); empty: the reader registry decides.
    std::optional<CsvLayout> csvLayout;
};

/// The recording protocol of thesis 5.4: still while the nodes start, still for zero-error
/// compensation, then repetitions separated by standing still. Durations in seconds.
struct ManifestProtocol {
    std::optional<int> adl; ///< thesis ADL number 1..10; empty when unknown
    std::string description;
    double nodeStartStillS = 5.0;
    double zeroErrorStillS = 5.0;
    int repetitions = 5;
    double restBetweenS = 5.0;
};

struct ManifestVideo {
    std::string view; ///< e.g. "front", "side"
    std::filesystem::path file;
    TimeNs offset = 0; ///< session time of the video's first frame
};

/// session.json. See docs/session-format.md for the schema.
struct SessionManifest {
    static constexpr int kSchemaVersion = 1;

    std::string subjectId;
    SegmentLengths segmentLengths;
    double samplingRateHz = 50.0;
    ManifestProtocol protocol;
    std::vector<ManifestNode> nodes;
    std::vector<ManifestVideo> videos;
    std::optional<std::filesystem::path> annotationsFile;

    /// Parses and validates a manifest; `file` names it in errors (SessionError / FormatError).
    static SessionManifest parse(std::string_view json, const std::filesystem::path& file);
    static SessionManifest load(const std::filesystem::path& file);
    nlohmann::json toJson() const;

    const ManifestNode* findNode(int id) const;
};

} // namespace inertialab
