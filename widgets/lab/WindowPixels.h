#pragma once

#include "core/video/VideoFrame.h"

class vtkRenderWindow;
class vtkUnsignedCharArray;

namespace inertialab {

/// What an off-screen VTK window rendered last, as a top-down RGB frame; `scratch` is reused
/// between calls to avoid an allocation per frame.
VideoFrame windowPixels(vtkRenderWindow* window, vtkUnsignedCharArray* scratch);

} // namespace inertialab
