#include "scene/WindowPixels.h"

#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace inertialab {

VideoFrame windowPixels(vtkRenderWindow* window, vtkUnsignedCharArray* scratch)
{
    const int* size = window->GetSize();
    VideoFrame frame(size[0], size[1]);
    copyWindowPixels(window, scratch, frame, 0, 0);
    return frame;
}

void copyWindowPixels(vtkRenderWindow* window, vtkUnsignedCharArray* scratch, VideoFrame& frame,
                      int x, int y, const RowColours* behind)
{
    const int* size = window->GetSize();
    const int width = size[0];
    const int height = size[1];
    // RGBA is the framebuffer's own layout: Mesa reads it back without a per-pixel conversion
    // (RGB took most of a 720p frame's read-back here); the alpha is dropped below.
    window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 0, scratch);
    const unsigned char* src = scratch->GetPointer(0);
    if (x < 0 || y < 0) {
        return; // not a place a pane is put
    }
    const int columns = std::min(width, frame.width - x);
    for (int row = 0; row < height && y + row < frame.height; ++row) {
        // OpenGL's rows run bottom to top.
        const unsigned char* in =
            src + static_cast<std::size_t>(height - 1 - row) * static_cast<std::size_t>(width) * 4;
        std::uint8_t* out = frame.pixel(x, y + row);
        if (behind == nullptr || static_cast<std::size_t>(row) >= behind->size()) {
            for (std::size_t c = 0; c < static_cast<std::size_t>(std::max(0, columns)); ++c) {
                out[3 * c] = in[4 * c];
                out[3 * c + 1] = in[4 * c + 1];
                out[3 * c + 2] = in[4 * c + 2];
            }
            continue;
        }
        const std::array<std::uint8_t, 3>& under = (*behind)[static_cast<std::size_t>(row)];
        for (std::size_t c = 0; c < static_cast<std::size_t>(std::max(0, columns)); ++c) {
            const unsigned char* p = in + 4 * c;
            std::uint8_t* q = out + 3 * c;
            if (p[3] == 255) { // the scene: most of what is not background
                q[0] = p[0];
                q[1] = p[1];
                q[2] = p[2];
            } else if (p[3] == 0) {
                q[0] = under[0];
                q[1] = under[1];
                q[2] = under[2];
            } else { // the edges of the text
                const int clear = 255 - p[3];
                for (int k = 0; k < 3; ++k) {
                    q[k] = static_cast<std::uint8_t>(std::min(
                        255, p[k] + (clear * under[static_cast<std::size_t>(k)] + 127) / 255));
                }
            }
        }
    }
}

} // namespace inertialab
