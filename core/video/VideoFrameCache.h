#pragma once

#include "core/video/VideoFrame.h"

#include <cstddef>
#include <list>
#include <memory>
#include <unordered_map>

namespace inertialab {

/// Decoded frames by index, least recently used dropped first: stepping back and forth around
/// the cursor shows frames without decoding them again. 720p RGB is 2.6 MB a frame.
class VideoFrameCache {
public:
    explicit VideoFrameCache(std::size_t capacity)
        : capacity_(capacity)
    {
    }

    /// nullptr when the frame is not held; a hit makes it the most recent.
    std::shared_ptr<const VideoFrame> find(std::size_t index);
    void insert(std::size_t index, std::shared_ptr<const VideoFrame> frame);
    void clear();
    std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        std::size_t index;
        std::shared_ptr<const VideoFrame> frame;
    };
    std::size_t capacity_;
    std::list<Entry> order_; ///< most recent first
    std::unordered_map<std::size_t, std::list<Entry>::iterator> entries_;
};

} // namespace inertialab
