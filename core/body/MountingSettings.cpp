#include "core/body/MountingSettings.h"

#include "core/Error.h"
#include "core/io/JsonInteger.h"
#include "core/io/VersionedJsonFile.h"
#include "core/session/ProcessingFolder.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace inertialab {

namespace {
constexpr int kSchemaVersion = 1;
} // namespace

std::filesystem::path MountingSettings::pathIn(const std::filesystem::path& sessionFolder)
{
    return ProcessingFolder::mounting(sessionFolder);
}

void MountingSettings::save(const std::filesystem::path& file) const
{
    VersionedJsonFile::save(file, kSchemaVersion, {{"nodes", toJson()}});
}

nlohmann::json MountingSettings::toJson() const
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
    return nodes;
}

MountingSettings MountingSettings::load(const std::filesystem::path& file)
{
    MountingSettings s;
    VersionedJsonFile::load(file, kSchemaVersion, "mounting",
                            [&](const nlohmann::json& j) { s = fromJson(j.at("nodes"), file); });
    return s;
}

MountingSettings MountingSettings::fromJson(const nlohmann::json& nodes,
                                            const std::filesystem::path& file)
{
    MountingSettings s;
    for (const nlohmann::json& n : nodes) {
        MountingCorrection c;
        c.rollDeg = n.value("roll_deg", 0.0);
        c.pitchDeg = n.value("pitch_deg", 0.0);
        c.yawDeg = n.value("yaw_deg", 0.0);
        const int id = jsonInteger<int>(n.at("id"), "a node's id", file);
        if (!std::isfinite(c.rollDeg) || !std::isfinite(c.pitchDeg) || !std::isfinite(c.yawDeg) ||
            std::abs(c.rollDeg) > 180.0 || std::abs(c.pitchDeg) > 180.0 ||
            std::abs(c.yawDeg) > 180.0) {
            throw FormatError("node " + std::to_string(id) +
                                  ": roll, pitch and yaw should be degrees within +-180.",
                              file);
        }
        if (!s.corrections.emplace(id, c).second) {
            throw FormatError("node " + std::to_string(id) + " is listed twice.", file);
        }
    }
    return s;
}

} // namespace inertialab
