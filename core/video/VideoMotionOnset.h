#pragma once

#include "core/video/VideoReader.h"

#include <cstddef>
#include <optional>

namespace inertialab {

/// The first frame where something in the picture moves after a still start: what a person
/// marks as "the first foot lift" when aligning a video on an event. A pixel counts as changed
/// when its luma differs from the first frame's by more than `lumaStep`; the picture moves when
/// more than `changedFraction` of the pixels examined have changed in this frame and in the
/// `persistFrames - 1` after it (coding noise flickers from frame to frame, movement goes on;
/// with B-frames coded coarser than the still keyframe a single frame can cross the line
/// before anything moves). The burned-in counter's box
/// at the top and a caption strip at the bottom (both change every frame) are left out.
class VideoMotionOnset {
public:
    struct Params {
        int lumaStep = 24;             ///< of 255
        double changedFraction = 2e-4; ///< of the pixels examined (180 of 921,600 at 720p)
        double captionFraction = 0.08; ///< bottom strip left out, of the height
        std::size_t persistFrames = 3; ///< 100 ms at 30 fps
    };

    /// Scans from frame `from` (the still reference) for at most `maxFrames`; empty when
    /// nothing moves.
    static std::optional<std::size_t> find(VideoReader& reader, std::size_t from = 0,
                                           std::size_t maxFrames = 3600);
    static std::optional<std::size_t> find(VideoReader& reader, const Params& params,
                                           std::size_t from, std::size_t maxFrames);
};

} // namespace inertialab
