#pragma once

#include <cstdint>

namespace inertialab {

/// A colour for the VTK scenes that are drawn without Qt (the avatar, the lab, clips), 0..255
/// per channel.
struct Rgb {
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;

    double redF() const { return r / 255.0; }
    double greenF() const { return g / 255.0; }
    double blueF() const { return b / 255.0; }
    bool operator==(const Rgb&) const = default;
};

/// One colour per node, by its place in the session (0-based): the avatar's node boxes, the
/// plots' legends and the clips use the same ones. Ten distinct hues (Tableau 10), repeated.
Rgb nodeRgb(int index);

} // namespace inertialab
