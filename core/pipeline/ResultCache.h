#pragma once

#include "core/body/SessionPose.h"
#include "core/pipeline/CacheFile.h"

#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace inertialab {

/// A session's computed results, kept so that nothing is computed twice (docs/cache.md):
/// node orientations by estimator in memory and on disk (processing/cache/, the step that
/// costs ~95 % of a pose), whole poses in memory for the session. Each result is stored under
/// the key of exactly what it depends on; a lookup with another key misses. Safe to use from
/// several threads (the pose and the comparison jobs share one).
class ResultCache {
public:
    using Tracks = CacheFile::Tracks;
    enum class From { Memory, Disk, Computed };

    /// `folder`: the disk cache's folder; empty keeps everything in memory only.
    explicit ResultCache(std::filesystem::path folder = {});

    const std::filesystem::path& folder() const { return folder_; }

    /// From memory, else from `name`'s file (when its key matches); null when neither holds
    /// them. `from` says which.
    std::shared_ptr<const Tracks> tracks(const std::string& name, const std::string& key,
                                         From* from = nullptr);
    /// Kept in memory and written to `name`'s file, replacing what it held. A file that cannot
    /// be written is not an error (a read-only session still works): writeError() says why.
    void putTracks(const std::string& name, const std::string& key,
                   const std::shared_ptr<const Tracks>& tracks);

    std::shared_ptr<const SessionPose> pose(const std::string& key);
    /// The last kMaxPoses poses asked for are kept; the oldest is dropped first.
    void putPose(const std::string& key, std::shared_ptr<const SessionPose> pose);

    /// Empty, or the sentence from the last disk write that failed.
    std::string writeError() const;

    static constexpr std::size_t kMaxPoses = 8;

private:
    std::filesystem::path fileFor(const std::string& name) const;

    std::filesystem::path folder_;
    mutable std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const Tracks>> tracks_;                 ///< by key
    std::list<std::pair<std::string, std::shared_ptr<const SessionPose>>> poses_; ///< newest first
    std::string writeError_;
};

} // namespace inertialab
