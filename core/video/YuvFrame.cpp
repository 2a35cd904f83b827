#include "core/video/YuvFrame.h"

#include <algorithm>
#include <cstring>

namespace inertialab {

void YuvFrame::paste(const YuvFrame& picture, int x, int y)
{
    x &= ~1;
    y &= ~1;
    const int w = std::min(picture.width, width - x);
    const int h = std::min(picture.height, height - y);
    if (w <= 0 || h <= 0) {
        return;
    }
    auto rows = [](std::vector<std::uint8_t>& to, int toStride,
                   const std::vector<std::uint8_t>& from, int fromStride, int x0, int y0, int cw,
                   int ch) {
        for (int r = 0; r < ch; ++r) {
            std::memcpy(to.data() + static_cast<std::size_t>(y0 + r) * toStride + x0,
                        from.data() + static_cast<std::size_t>(r) * fromStride,
                        static_cast<std::size_t>(cw));
        }
    };
    rows(this->y, width, picture.y, picture.width, x, y, w, h);
    rows(u, width / 2, picture.u, picture.width / 2, x / 2, y / 2, w / 2, h / 2);
    rows(v, width / 2, picture.v, picture.width / 2, x / 2, y / 2, w / 2, h / 2);
}

} // namespace inertialab
