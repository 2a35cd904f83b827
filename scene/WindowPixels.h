#pragma once

#include "core/video/VideoFrame.h"

#include <array>
#include <cstdint>
#include <vector>

class vtkRenderWindow;
class vtkUnsignedCharArray;

namespace inertialab {

/// What an off-screen VTK window rendered last, as a top-down RGB frame; `scratch` is reused
/// between calls to avoid an allocation per frame.
VideoFrame windowPixels(vtkRenderWindow* window, vtkUnsignedCharArray* scratch);

/// A colour per row of a window, top to bottom.
using RowColours = std::vector<std::array<std::uint8_t, 3>>;

/// The same pixels written straight into `frame` with their top-left corner at (x, y), cut to
/// the frame: one pass instead of a frame of their own and a copy. With `behind`, the window's
/// pixels are taken as premultiplied by their alpha (as VTK blends over a clear background of
/// alpha 0) and laid over that row's colour.
void copyWindowPixels(vtkRenderWindow* window, vtkUnsignedCharArray* scratch, VideoFrame& frame,
                      int x, int y, const RowColours* behind = nullptr);

} // namespace inertialab
