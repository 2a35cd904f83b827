#pragma once

#include "core/video/VideoFrame.h"
#include "core/video/YuvFrame.h"

struct SwsContext;

namespace inertialab {

/// Converts RGB pictures to YUV 4:2:0 with libswscale (the same BT.601 conversion VideoWriter
/// applies to RGB frames). Whole frames only: libswscale's SIMD writes up to 15 bytes past
/// the end of a row, which in a region of a larger frame lands in the next pane. Keeps its
/// context between calls of one size; one converter per thread.
class YuvConverter {
public:
    YuvConverter() = default;
    ~YuvConverter();
    YuvConverter(const YuvConverter&) = delete;
    YuvConverter& operator=(const YuvConverter&) = delete;

    /// `picture` (even sides) written into `into`, which must have its size.
    void convert(const VideoFrame& picture, YuvFrame& into);
    /// `picture` as a frame of its own.
    YuvFrame converted(const VideoFrame& picture);

private:
    SwsContext* context_ = nullptr;
};

} // namespace inertialab
