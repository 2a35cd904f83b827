#pragma once

#include "core/video/VideoFrame.h"

#include <optional>

namespace inertialab {

/// The frame counter burned into synthetic lab videos: six seven-segment digits, white on a
/// black box in the top-left corner, sized to the picture (a digit is 1/20 of the height). Drawn
/// as solid blocks so that it survives H.264 and MJPEG compression and can be read back, which
/// is how tests check that a seek shows exactly the frame asked for.
class FrameCounterStamp {
public:
    static constexpr int kDigits = 6;

    /// Draws `number` (0..999999; larger wraps) into the frame.
    static void draw(VideoFrame& frame, int number);
    /// Reads the counter back; empty when the box does not hold six clean digits.
    static std::optional<int> read(const VideoFrame& frame);
    /// The box the counter covers, pixels: what motion detection on the picture must skip.
    struct Box {
        int x = 0;
        int y = 0;
        int width = 0;
        int height = 0;
    };
    static Box box(int frameWidth, int frameHeight);
};

} // namespace inertialab
