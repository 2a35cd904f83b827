#include "core/video/VideoSyncSettings.h"

#include "core/Error.h"
#include "core/io/JsonInteger.h"
#include "core/io/VersionedJsonFile.h"
#include "core/session/ProcessingFolder.h"

#include <nlohmann/json.hpp>

namespace inertialab {

namespace {
constexpr int kSchemaVersion = 1;
} // namespace

std::filesystem::path VideoSyncSettings::pathIn(const std::filesystem::path& sessionFolder)
{
    return ProcessingFolder::videoSync(sessionFolder);
}

void VideoSyncSettings::save(const std::filesystem::path& file) const
{
    VersionedJsonFile::save(file, kSchemaVersion, {{"videos", toJson()}});
}

nlohmann::json VideoSyncSettings::toJson() const
{
    nlohmann::json videos = nlohmann::json::array();
    for (const auto& [name, offset] : offsets) {
        videos.push_back({{"file", name}, {"offset_ns", offset}});
    }
    return videos;
}

VideoSyncSettings VideoSyncSettings::load(const std::filesystem::path& file)
{
    VideoSyncSettings s;
    VersionedJsonFile::load(file, kSchemaVersion, "video-sync",
                            [&](const nlohmann::json& j) { s = fromJson(j.at("videos"), file); });
    return s;
}

VideoSyncSettings VideoSyncSettings::fromJson(const nlohmann::json& videos,
                                              const std::filesystem::path& file)
{
    VideoSyncSettings s;
    for (const nlohmann::json& v : videos) {
        const std::string name = v.at("file").get<std::string>();
        const auto offset = jsonInteger<TimeNs>(v.at("offset_ns"), name + "'s offset_ns", file);
        if (!s.offsets.emplace(name, offset).second) {
            throw FormatError("the video " + name + " is listed twice.", file);
        }
    }
    return s;
}

std::vector<ManifestVideo> VideoSyncSettings::appliedTo(std::vector<ManifestVideo> videos) const
{
    for (ManifestVideo& v : videos) {
        const auto it = offsets.find(v.file.generic_string());
        if (it != offsets.end()) {
            v.offset = it->second;
        }
    }
    return videos;
}

std::vector<ManifestVideo> VideoSyncSettings::applied(const std::filesystem::path& sessionFolder,
                                                      std::vector<ManifestVideo> videos)
{
    VideoSyncSettings saved;
    try {
        saved = load(pathIn(sessionFolder));
    } catch (const Error&) {
        return videos;
    }
    return saved.appliedTo(std::move(videos));
}

} // namespace inertialab
