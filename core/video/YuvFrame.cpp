#include "core/video/YuvFrame.h"

#include <algorithm>
#include <cstring>

namespace inertialab {

void YuvFrame::paste(const YuvFrame& picture, int x, int y)
{
    // On even pixels, cut to this frame on every side, whole 2 x 2 blocks only.
    x &= ~1;
    y &= ~1;
    const int left = std::max(0, -x);
    const int top = std::max(0, -y);
    const int w = (std::min(picture.width, width - x) - left) & ~1;
    const int h = (std::min(picture.height, height - y) - top) & ~1;
    if (w <= 0 || h <= 0 ||
        picture.y.size() < static_cast<std::size_t>(picture.width) * picture.height) {
        return;
    }
    auto rows = [](std::vector<std::uint8_t>& to, int toStride,
                   const std::vector<std::uint8_t>& from, int fromStride, int toX, int toY,
                   int fromX, int fromY, int cw, int ch) {
        for (int r = 0; r < ch; ++r) {
            std::memcpy(to.data() + static_cast<std::size_t>(toY + r) * toStride + toX,
                        from.data() + static_cast<std::size_t>(fromY + r) * fromStride + fromX,
                        static_cast<std::size_t>(cw));
        }
    };
    rows(this->y, width, picture.y, picture.width, x + left, y + top, left, top, w, h);
    const int cw = width / 2;
    const int pw = picture.width / 2;
    rows(u, cw, picture.u, pw, (x + left) / 2, (y + top) / 2, left / 2, top / 2, w / 2, h / 2);
    rows(v, cw, picture.v, pw, (x + left) / 2, (y + top) / 2, left / 2, top / 2, w / 2, h / 2);
}

} // namespace inertialab
