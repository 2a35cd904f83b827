#include "core/pipeline/ResultCache.h"

#include <exception>

namespace inertialab {

ResultCache::ResultCache(std::filesystem::path folder)
    : folder_(std::move(folder))
{
}

std::filesystem::path ResultCache::fileFor(const std::string& name) const
{
    // Estimator ids and such: anything but letters, digits, '-' and '_' becomes '_', so no
    // name reaches outside the folder.
    std::string safe = name;
    for (char& c : safe) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '-' || c == '_';
        c = ok ? c : '_';
    }
    return folder_ / (safe + ".bin");
}

std::shared_ptr<const ResultCache::Tracks> ResultCache::tracks(const std::string& name,
                                                               const std::string& key, From* from)
{
    {
        const std::lock_guard lock(mutex_);
        if (const auto it = tracks_.find(key); it != tracks_.end()) {
            if (from != nullptr) {
                *from = From::Memory;
            }
            return it->second;
        }
    }
    if (folder_.empty()) {
        return nullptr;
    }
    std::optional<Tracks> read = CacheFile::read(fileFor(name), key);
    if (!read) {
        return nullptr;
    }
    auto shared = std::make_shared<const Tracks>(std::move(*read));
    const std::lock_guard lock(mutex_);
    tracks_.emplace(key, shared);
    if (from != nullptr) {
        *from = From::Disk;
    }
    return shared;
}

void ResultCache::putTracks(const std::string& name, const std::string& key,
                            const std::shared_ptr<const Tracks>& tracks)
{
    {
        const std::lock_guard lock(mutex_);
        tracks_[key] = tracks;
    }
    if (folder_.empty() || !tracks) {
        return;
    }
    try {
        CacheFile::write(fileFor(name), key, *tracks);
    } catch (const std::exception& e) {
        const std::lock_guard lock(mutex_);
        writeError_ = e.what();
    }
}

std::shared_ptr<const SessionPose> ResultCache::pose(const std::string& key)
{
    const std::lock_guard lock(mutex_);
    for (auto it = poses_.begin(); it != poses_.end(); ++it) {
        if (it->first == key) {
            poses_.splice(poses_.begin(), poses_, it); // the newest again
            return poses_.front().second;
        }
    }
    return nullptr;
}

void ResultCache::putPose(const std::string& key, std::shared_ptr<const SessionPose> pose)
{
    const std::lock_guard lock(mutex_);
    poses_.remove_if([&](const auto& entry) { return entry.first == key; });
    poses_.emplace_front(key, std::move(pose));
    while (poses_.size() > kMaxPoses) {
        poses_.pop_back();
    }
}

std::string ResultCache::writeError() const
{
    const std::lock_guard lock(mutex_);
    return writeError_;
}

} // namespace inertialab
