#pragma once

#include "core/body/MountingCorrection.h"

#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>

namespace inertialab {

/// The user's mounting corrections for a session, by node id: processing/mounting.json in the
/// session folder (docs/session-format.md), never beside or over the raw data.
struct MountingSettings {
    std::map<int, MountingCorrection> corrections;

    static std::filesystem::path pathIn(const std::filesystem::path& sessionFolder);
    /// Atomic (write, fsync, rename); creates the folder. Nodes without a correction are left
    /// out.
    void save(const std::filesystem::path& file) const;
    /// No file: no corrections. Throws FormatError naming the file (and the line, for bad JSON)
    /// when it is not a mounting file.
    static MountingSettings load(const std::filesystem::path& file);

    /// The "nodes" array of the file (what ProcessingSettings embeds).
    nlohmann::json toJson() const;
    /// Throws FormatError naming `file` for a correction out of range or a node listed twice.
    static MountingSettings fromJson(const nlohmann::json& nodes,
                                     const std::filesystem::path& file);
};

} // namespace inertialab
