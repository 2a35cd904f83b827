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

void YuvConverter::convert(const VideoFrame& picture, YuvFrame& into, int x, int y)
{
    if (picture.width % 2 != 0 || picture.height % 2 != 0 || x % 2 != 0 || y % 2 != 0 || x < 0 ||
        y < 0 || x + picture.width > into.width || y + picture.height > into.height) {
        throw Error("a " + std::to_string(picture.width) + "x" + std::to_string(picture.height) +
                    " picture at (" + std::to_string(x) + ", " + std::to_string(y) +
                    ") does not fit a " + std::to_string(into.width) + "x" +
                    std::to_string(into.height) + " YUV 4:2:0 frame on even pixels.");
    }
    context_ = sws_getCachedContext(context_, picture.width, picture.height, AV_PIX_FMT_RGB24,
                                    picture.width, picture.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                                    nullptr, nullptr, nullptr);
    if (context_ == nullptr) {
        throw Error("libswscale cannot convert RGB to YUV 4:2:0 here.");
    }
    const int cw = into.width / 2;
    const std::uint8_t* source[4] = {picture.rgb.data(), nullptr, nullptr, nullptr};
    const int sourceStrides[4] = {3 * picture.width, 0, 0, 0};
    std::uint8_t* planes[4] = {
        into.y.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(into.width) +
            static_cast<std::size_t>(x),
        into.u.data() + static_cast<std::size_t>(y / 2) * static_cast<std::size_t>(cw) +
            static_cast<std::size_t>(x / 2),
        into.v.data() + static_cast<std::size_t>(y / 2) * static_cast<std::size_t>(cw) +
            static_cast<std::size_t>(x / 2),
        nullptr};
    const int strides[4] = {into.width, cw, cw, 0};
    sws_scale(context_, source, sourceStrides, 0, picture.height, planes, strides);
}

YuvFrame YuvConverter::converted(const VideoFrame& picture)
{
    YuvFrame out(picture.width, picture.height);
    convert(picture, out, 0, 0);
    return out;
}

} // namespace inertialab
