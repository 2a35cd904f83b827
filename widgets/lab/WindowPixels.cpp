#include "widgets/lab/WindowPixels.h"

#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

namespace inertialab {

VideoFrame windowPixels(vtkRenderWindow* window, vtkUnsignedCharArray* scratch)
{
    const int* size = window->GetSize();
    const int width = size[0];
    const int height = size[1];
    // RGBA is the framebuffer's own layout: Mesa reads it back without a per-pixel conversion
    // (RGB took most of a 720p frame's read-back here); the alpha is dropped below.
    window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, scratch);
    VideoFrame frame(width, height);
    const unsigned char* src = scratch->GetPointer(0);
    for (int y = 0; y < height; ++y) { // OpenGL's rows run bottom to top
        const auto w = static_cast<std::size_t>(width);
        const unsigned char* in = src + static_cast<std::size_t>(height - 1 - y) * w * 4;
        std::uint8_t* out = frame.rgb.data() + static_cast<std::size_t>(y) * w * 3;
        for (std::size_t x = 0; x < w; ++x) {
            out[3 * x] = in[4 * x];
            out[3 * x + 1] = in[4 * x + 1];
            out[3 * x + 2] = in[4 * x + 2];
        }
    }
    return frame;
}

} // namespace inertialab
