#pragma once

#include "core/video/VideoFrame.h"
#include "core/video/YuvFrame.h"

struct SwsContext;

namespace inertialab {

/// Converts RGB pictures into a region of a YUV 4:2:0 frame with libswscale (the same BT.601
/// conversion VideoWriter applies to RGB frames). Keeps its context between calls of one size;
/// one converter per thread.
class YuvConverter {
public:
    YuvConverter() = default;
    ~YuvConverter();
    YuvConverter(const YuvConverter&) = delete;
    YuvConverter& operator=(const YuvConverter&) = delete;

    /// `picture` (even sides) written into `into` with its top-left corner at (x, y), both
    /// even; it must fit.
    void convert(const VideoFrame& picture, YuvFrame& into, int x, int y);
    /// `picture` as a frame of its own.
    YuvFrame converted(const VideoFrame& picture);

private:
    SwsContext* context_ = nullptr;
};

} // namespace inertialab
