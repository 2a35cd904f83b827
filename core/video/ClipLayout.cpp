#include "core/video/ClipLayout.h"

#include "core/Error.h"

#include <algorithm>

namespace inertialab {

ClipLayout::Arrangement ClipLayout::parse(const std::string& name)
{
    if (name == "grid") {
        return Arrangement::Grid;
    }
    if (name == "row") {
        return Arrangement::Row;
    }
    throw Error("the clip layout is grid or row, not \"" + name + "\".");
}

ClipLayout ClipLayout::make(int width, int height, int videoCount, Arrangement arrangement)
{
    if (width < 320 || height < 240 || width % 2 != 0 || height % 2 != 0) {
        throw Error("a clip is at least 320 x 240 pixels with even sides, not " +
                    std::to_string(width) + " x " + std::to_string(height) + ".");
    }
    ClipLayout l;
    // Even sides and corners throughout: a clip is put together in YUV 4:2:0, whose colour
    // planes have a sample per 2 x 2 pixels.
    const int headerH = std::max(20, height / 16) & ~1;
    const int plotH = std::max(48, height / 5) & ~1;
    const int mainY = headerH;
    const int mainH = height - headerH - plotH;
    l.header = {0, 0, width, headerH};
    l.plot = {0, height - plotH, width, plotH};
    const int n = std::max(0, videoCount);
    if (n == 0) {
        l.avatar = {0, mainY, width, mainH};
        return l;
    }
    if (arrangement == Arrangement::Row || n == 1) {
        const int pane = (width / (n + 1)) & ~1;
        l.avatar = {0, mainY, width - n * pane, mainH};
        for (int i = 0; i < n; ++i) {
            l.videos.push_back({width - (n - i) * pane, mainY, pane, mainH});
        }
        return l;
    }
    // Grid: the videos stacked on the right, each as wide as its height allows at 16:9.
    const int each = (mainH / n) & ~1;
    const int videoW = std::min(width / 2, each * 16 / 9) & ~1;
    l.avatar = {0, mainY, width - videoW, mainH};
    for (int i = 0; i < n; ++i) {
        l.videos.push_back(
            {width - videoW, mainY + i * each, videoW, i + 1 < n ? each : mainH - i * each});
    }
    return l;
}

} // namespace inertialab
