#include "widgets/NodePalette.h"

#include "scene/Rgb.h"

namespace inertialab {

QColor nodeColor(int index)
{
    const Rgb c = nodeRgb(index);
    return {c.r, c.g, c.b};
}

} // namespace inertialab
