#pragma once

#include <cstdint>
#include <vector>

namespace inertialab {

/// A picture in the encoder's own layout: 8-bit YUV 4:2:0 (BT.601, limited range, as libswscale
/// converts by default), three planes without padding. Even width and height. Clips are put
/// together in it, so no frame is converted from RGB as a whole.
struct YuvFrame {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> y; ///< width x height
    std::vector<std::uint8_t> u; ///< width/2 x height/2
    std::vector<std::uint8_t> v; ///< width/2 x height/2

    YuvFrame() = default;
    YuvFrame(int w, int h)
        : width(w)
        , height(h)
        , y(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 16)
        , u(static_cast<std::size_t>(w / 2) * static_cast<std::size_t>(h / 2), 128)
        , v(static_cast<std::size_t>(w / 2) * static_cast<std::size_t>(h / 2), 128)
    {
    }
    int chromaWidth() const { return width / 2; }

    /// `picture` (even sides) copied in with its top-left corner at (x, y), rounded down to
    /// even, cut to this frame on every side.
    void paste(const YuvFrame& picture, int x, int y);
};

} // namespace inertialab
