#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace inertialab {

/// One cached result on disk: a track of quaternions per node, with the key it was computed
/// for and a checksum (the layout is in docs/cache.md). Read whole with one read: a session's
/// tracks are a few MB, which the page cache serves in about a millisecond, so mapping the file
/// would gain nothing and make a truncated file a crash instead of a miss.
class CacheFile {
public:
    using Tracks = std::vector<std::vector<Eigen::Quaterniond>>;

    /// Atomic (AtomicFile); creates the folder. Throws Error naming the file on failure.
    static void write(const std::filesystem::path& file, std::string_view key,
                      const Tracks& tracks);
    /// The tracks, or nullopt when the file is missing, truncated, corrupted, of another format
    /// version or byte order, or written for another key. Never throws for the file's content.
    static std::optional<Tracks> read(const std::filesystem::path& file, std::string_view key);
};

} // namespace inertialab
