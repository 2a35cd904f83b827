#include "core/video/VideoSyncSettings.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/JsonText.h"

#include <nlohmann/json.hpp>

namespace inertialab {

namespace {
constexpr int kSchemaVersion = 1;
} // namespace

std::filesystem::path VideoSyncSettings::pathIn(const std::filesystem::path& sessionFolder)
{
    return sessionFolder / "processing" / "video-sync.json";
}

void VideoSyncSettings::save(const std::filesystem::path& file) const
{
    nlohmann::json videos = nlohmann::json::array();
    for (const auto& [name, offset] : offsets) {
        videos.push_back({{"file", name}, {"offset_ns", offset}});
    }
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) {
        throw Error("cannot create the folder " + file.parent_path().string() + ": " +
                    ec.message() + ".");
    }
    const nlohmann::json out = {{"schema_version", kSchemaVersion}, {"videos", videos}};
    AtomicFile::write(file, out.dump(2) + "\n");
}

VideoSyncSettings VideoSyncSettings::load(const std::filesystem::path& file)
{
    VideoSyncSettings s;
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
        for (const nlohmann::json& v : j.at("videos")) {
            const std::string name = v.at("file").get<std::string>();
            if (!s.offsets.emplace(name, v.at("offset_ns").get<TimeNs>()).second) {
                throw FormatError("the video " + name + " is listed twice.", file);
            }
        }
    } catch (const nlohmann::json::exception& e) {
        throw FormatError(std::string("not a video-sync file: ") + e.what() + ".", file);
    }
    return s;
}

} // namespace inertialab
