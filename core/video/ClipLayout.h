#pragma once

#include <string>
#include <vector>

namespace inertialab {

/// A rectangle of a picture, pixels, from its top-left corner.
struct PixelRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;

    bool operator==(const PixelRect&) const = default;
};

/// Where an exported clip puts its parts: a header line (label, time, subject), the avatar,
/// the videos (each letterboxed into its pane) and the plot strip along the bottom.
///   grid: the avatar on the left, the videos stacked on the right (one: beside it);
///   row:  the avatar and the videos side by side, in equal panes.
struct ClipLayout {
    enum class Arrangement { Grid, Row };

    PixelRect header;
    PixelRect avatar;
    std::vector<PixelRect> videos;
    PixelRect plot;

    /// Throws Error for a picture under 320 x 240 or odd sides (H.264's 4:2:0 needs even ones).
    static ClipLayout make(int width, int height, int videoCount, Arrangement arrangement);
    /// "grid" or "row"; throws Error naming the word otherwise.
    static Arrangement parse(const std::string& name);
};

} // namespace inertialab
