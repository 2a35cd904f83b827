#pragma once

#include <QColor>

namespace inertialab {

/// One colour per node, by its place in the session (0-based): the avatar's node boxes and the
/// plots' legends use the same ones. Ten distinct hues (Tableau 10), then repeated.
QColor nodeColor(int index);

} // namespace inertialab
