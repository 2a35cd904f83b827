#include "core/body/MountingSettings.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/JsonText.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace inertialab {

namespace {
constexpr int kSchemaVersion = 1;
} // namespace

std::filesystem::path MountingSettings::pathIn(const std::filesystem::path& sessionFolder)
{
    return sessionFolder / "processing" / "mounting.json";
}

void MountingSettings::save(const std::filesystem::path& file) const
{
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& [id, c] : corrections) {
        if (!c.isZero()) {
            nodes.push_back({{"id", id},
                             {"roll_deg", c.rollDeg},
                             {"pitch_deg", c.pitchDeg},
                             {"yaw_deg", c.yawDeg}});
        }
    }
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) {
        throw Error("cannot create the folder " + file.parent_path().string() + ": " +
                    ec.message() + ".");
    }
    const nlohmann::json out = {{"schema_version", kSchemaVersion}, {"nodes", nodes}};
    AtomicFile::write(file, out.dump(2) + "\n");
}

MountingSettings MountingSettings::load(const std::filesystem::path& file)
{
    MountingSettings s;
    if (!std::filesystem::exists(file)) {
        return s;
    }
    const nlohmann::json j = JsonText::load(file);
    try {
        if (j.at("schema_version").get<int>() != kSchemaVersion) {
            throw FormatError("schema_version " + j.at("schema_version").dump() +
                                  " is not one this version reads (expected " +
                                  std::to_string(kSchemaVersion) + ").",
                              file);
        }
        for (const nlohmann::json& n : j.at("nodes")) {
            MountingCorrection c;
            c.rollDeg = n.value("roll_deg", 0.0);
            c.pitchDeg = n.value("pitch_deg", 0.0);
            c.yawDeg = n.value("yaw_deg", 0.0);
            const int id = n.at("id").get<int>();
            if (!std::isfinite(c.rollDeg) || !std::isfinite(c.pitchDeg) ||
                !std::isfinite(c.yawDeg) || std::abs(c.rollDeg) > 180.0 ||
                std::abs(c.pitchDeg) > 180.0 || std::abs(c.yawDeg) > 180.0) {
                throw FormatError("node " + std::to_string(id) +
                                      ": roll, pitch and yaw should be degrees within +-180.",
                                  file);
            }
            if (!s.corrections.emplace(id, c).second) {
                throw FormatError("node " + std::to_string(id) + " is listed twice.", file);
            }
        }
    } catch (const nlohmann::json::exception& e) {
        throw FormatError(std::string("not a mounting file: ") + e.what() + ".", file);
    }
    return s;
}

} // namespace inertialab
