#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string_view>

namespace inertialab {

/// The session's own settings files (processing/*.json): one JSON object with a schema_version
/// beside its fields, saved atomically and read back with sentences naming the file.
class VersionedJsonFile {
public:
    /// Writes `fields` with "schema_version" added, creating the folder; atomic (AtomicFile).
    static void save(const std::filesystem::path& file, int schemaVersion,
                     const nlohmann::json& fields);

    /// False when the file does not exist. Otherwise checks the schema_version and calls
    /// `read` with the whole object; a missing or mistyped field becomes a FormatError saying
    /// the file is "not a <kind> file".
    static bool load(const std::filesystem::path& file, int schemaVersion, std::string_view kind,
                     const std::function<void(const nlohmann::json&)>& read);
};

} // namespace inertialab
