#include "core/video/VideoScaler.h"

#include "core/Error.h"

extern "C" {
#include <libswscale/swscale.h>
}

namespace inertialab {

VideoScaler::~VideoScaler()
{
    sws_freeContext(context_);
}

VideoFrame VideoScaler::scaled(const VideoFrame& frame, int width, int height)
{
    context_ =
        sws_getCachedContext(context_, frame.width, frame.height, AV_PIX_FMT_RGB24, width, height,
                             AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (context_ == nullptr) {
        throw Error("cannot scale a video frame to " + std::to_string(width) + "x" +
                    std::to_string(height) + ".");
    }
    VideoFrame out(width, height);
    const std::uint8_t* src[4] = {frame.rgb.data(), nullptr, nullptr, nullptr};
    const int srcStride[4] = {3 * frame.width, 0, 0, 0};
    std::uint8_t* dst[4] = {out.rgb.data(), nullptr, nullptr, nullptr};
    const int dstStride[4] = {3 * width, 0, 0, 0};
    sws_scale(context_, src, srcStride, 0, frame.height, dst, dstStride);
    return out;
}

} // namespace inertialab
