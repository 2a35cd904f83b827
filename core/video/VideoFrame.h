#pragma once

#include <cstdint>
#include <vector>

namespace inertialab {

/// One decoded or rendered picture: 8-bit RGB, rows top to bottom, no padding between rows.
struct VideoFrame {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; ///< width * height * 3 bytes

    VideoFrame() = default;
    VideoFrame(int w, int h)
        : width(w)
        , height(h)
        , rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0)
    {
    }
    bool isEmpty() const { return width <= 0 || height <= 0; }
    std::uint8_t* pixel(int x, int y)
    {
        return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x)) *
                                3;
    }
    const std::uint8_t* pixel(int x, int y) const
    {
        return rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                             static_cast<std::size_t>(x)) *
                                3;
    }
};

} // namespace inertialab
