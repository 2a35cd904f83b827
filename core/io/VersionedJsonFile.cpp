#include "core/io/VersionedJsonFile.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/JsonInteger.h"
#include "core/io/JsonText.h"
#include "core/session/ProcessingFolder.h"

#include <nlohmann/json.hpp>

namespace inertialab {

void VersionedJsonFile::save(const std::filesystem::path& file, int schemaVersion,
                             const nlohmann::json& fields)
{
    ProcessingFolder::refuseLinks(file);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) {
        throw Error("cannot create the folder " + file.parent_path().string() + ": " +
                        ec.message() + ".",
                    file);
    }
    nlohmann::json out = fields;
    out["schema_version"] = schemaVersion;
    AtomicFile::write(file, out.dump(2) + "\n");
}

bool VersionedJsonFile::load(const std::filesystem::path& file, int schemaVersion,
                             std::string_view kind,
                             const std::function<void(const nlohmann::json&)>& read)
{
    if (!std::filesystem::exists(file)) {
        return false;
    }
    const nlohmann::json j = JsonText::load(file);
    try {
        if (jsonInteger<int>(j.at("schema_version"), "schema_version", file) != schemaVersion) {
            throw FormatError("schema_version " + j.at("schema_version").dump() +
                                  " is not one this version reads (expected " +
                                  std::to_string(schemaVersion) + ").",
                              file);
        }
        read(j);
    } catch (const nlohmann::json::exception& e) {
        throw FormatError("not a " + std::string(kind) + " file: " + e.what() + ".", file);
    }
    return true;
}

} // namespace inertialab
