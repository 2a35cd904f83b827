#pragma once

#include "core/Time.h"
#include "core/session/SessionManifest.h"

#include <filesystem>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace inertialab {

/// The user's video offsets for a session, by the video's file as session.json names it
/// (e.g. "videos/front.mp4"): processing/video-sync.json (docs/session-format.md). They replace
/// the manifest's offsets, which are what the recording set-up wrote and are never changed.
struct VideoSyncSettings {
    std::map<std::string, TimeNs> offsets;

    static std::filesystem::path pathIn(const std::filesystem::path& sessionFolder);
    /// Atomic (write, fsync, rename); creates the folder.
    void save(const std::filesystem::path& file) const;
    /// No file: no offsets. Throws FormatError naming the file when it is not a video-sync file.
    static VideoSyncSettings load(const std::filesystem::path& file);
    /// The "videos" array of the file (what ProcessingSettings embeds).
    nlohmann::json toJson() const;
    /// Throws FormatError naming `file` for a video listed twice.
    static VideoSyncSettings fromJson(const nlohmann::json& videos,
                                      const std::filesystem::path& file);
    /// The videos with these offsets where they name them (the others keep theirs).
    std::vector<ManifestVideo> appliedTo(std::vector<ManifestVideo> videos) const;
    /// The manifest's videos with the user's offsets from the session's video-sync file; a
    /// file that cannot be read leaves the manifest's offsets (the workbench reports it).
    static std::vector<ManifestVideo> applied(const std::filesystem::path& sessionFolder,
                                              std::vector<ManifestVideo> videos);
};

} // namespace inertialab
