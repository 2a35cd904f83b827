#pragma once

#include <filesystem>

namespace inertialab {

/// The one place that knows where a session's derived files live: processing/ in the session
/// folder (docs/session-format.md). Raw data is never written; everything InertiaLab saves for
/// a session goes here, and deleting processing/cache/ loses nothing.
struct ProcessingFolder {
    static std::filesystem::path of(const std::filesystem::path& sessionFolder)
    {
        return sessionFolder / "processing";
    }
    static std::filesystem::path syncReport(const std::filesystem::path& sessionFolder)
    {
        return of(sessionFolder) / "sync.json";
    }
    static std::filesystem::path mounting(const std::filesystem::path& sessionFolder)
    {
        return of(sessionFolder) / "mounting.json";
    }
    static std::filesystem::path videoSync(const std::filesystem::path& sessionFolder)
    {
        return of(sessionFolder) / "video-sync.json";
    }
    static std::filesystem::path annotations(const std::filesystem::path& sessionFolder)
    {
        return of(sessionFolder) / "annotations.json";
    }
    /// Results kept so as not to compute them again (ResultCache).
    static std::filesystem::path cacheIn(const std::filesystem::path& sessionFolder)
    {
        return of(sessionFolder) / "cache";
    }
};

} // namespace inertialab
