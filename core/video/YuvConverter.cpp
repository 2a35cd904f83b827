#include "core/video/YuvConverter.h"

#include "core/Error.h"

extern "C" {
#include <libswscale/swscale.h>
}

namespace inertialab {

YuvConverter::~YuvConverter()
{
    sws_freeContext(context_);
}

void YuvConverter::convert(const VideoFrame& picture, YuvFrame& into)
{
    if (picture.width % 2 != 0 || picture.height % 2 != 0 || picture.width != into.width ||
        picture.height != into.height ||
        picture.rgb.size() != static_cast<std::size_t>(picture.width) * picture.height * 3) {
        throw Error("a " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
                    " RGB picture does not convert into a " + std::to_string(into.width) + "x" +
                    std::to_string(into.height) + " YUV 4:2:0 frame (even sides, the same size).");
    }
    context_ = sws_getCachedContext(context_, picture.width, picture.height, AV_PIX_FMT_RGB24,
                                    picture.width, picture.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                                    nullptr, nullptr, nullptr);
    if (context_ == nullptr) {
        throw Error("libswscale cannot convert RGB to YUV 4:2:0 here.");
    }
    const std::uint8_t* source[4] = {picture.rgb.data(), nullptr, nullptr, nullptr};
    const int sourceStrides[4] = {3 * picture.width, 0, 0, 0};
    std::uint8_t* planes[4] = {into.y.data(), into.u.data(), into.v.data(), nullptr};
    const int strides[4] = {into.width, into.width / 2, into.width / 2, 0};
    sws_scale(context_, source, sourceStrides, 0, picture.height, planes, strides);
}

YuvFrame YuvConverter::converted(const VideoFrame& picture)
{
    YuvFrame out(picture.width, picture.height);
    convert(picture, out);
    return out;
}

} // namespace inertialab
