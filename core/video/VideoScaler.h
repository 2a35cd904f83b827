#pragma once

#include "core/video/VideoFrame.h"

struct SwsContext;

namespace inertialab {

/// Resizes RGB frames with libswscale (bilinear, SIMD): a 720p frame to a dock-sized picture in
/// about a millisecond, a fraction of what a general image library's smooth scaling costs.
/// Keeps its conversion context between calls; one scaler per thread.
class VideoScaler {
public:
    VideoScaler() = default;
    ~VideoScaler();
    VideoScaler(const VideoScaler&) = delete;
    VideoScaler& operator=(const VideoScaler&) = delete;

    /// `frame` scaled to width x height (both > 0).
    VideoFrame scaled(const VideoFrame& frame, int width, int height);

private:
    SwsContext* context_ = nullptr;
};

} // namespace inertialab
