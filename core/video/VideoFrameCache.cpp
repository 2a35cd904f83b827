#include "core/video/VideoFrameCache.h"

namespace inertialab {

std::shared_ptr<const VideoFrame> VideoFrameCache::find(std::size_t index)
{
    const auto it = entries_.find(index);
    if (it == entries_.end()) {
        return nullptr;
    }
    order_.splice(order_.begin(), order_, it->second);
    return it->second->frame;
}

void VideoFrameCache::insert(std::size_t index, std::shared_ptr<const VideoFrame> frame)
{
    if (capacity_ == 0) {
        return;
    }
    if (const auto it = entries_.find(index); it != entries_.end()) {
        it->second->frame = std::move(frame);
        order_.splice(order_.begin(), order_, it->second);
        return;
    }
    order_.push_front({index, std::move(frame)});
    entries_[index] = order_.begin();
    while (order_.size() > capacity_) {
        entries_.erase(order_.back().index);
        order_.pop_back();
    }
}

void VideoFrameCache::clear()
{
    order_.clear();
    entries_.clear();
}

} // namespace inertialab
