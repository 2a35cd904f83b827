#include "core/video/VideoMotionOnset.h"

#include "core/video/FrameCounterStamp.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace inertialab {
namespace {

int luma(const std::uint8_t* p)
{
    return (77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8;
}

} // namespace

std::optional<std::size_t> VideoMotionOnset::find(VideoReader& reader, std::size_t from,
                                                  std::size_t maxFrames)
{
    return find(reader, Params{}, from, maxFrames);
}

std::optional<std::size_t> VideoMotionOnset::find(VideoReader& reader, const Params& params,
                                                  std::size_t from, std::size_t maxFrames)
{
    const std::size_t frames = reader.info().frames;
    if (from >= frames) {
        return std::nullopt;
    }
    const auto reference = reader.frame(from);
    const int w = reference->width;
    const int h = reference->height;
    const FrameCounterStamp::Box box = FrameCounterStamp::box(w, h);
    const int top = box.y + box.height;
    const int bottom = h - static_cast<int>(params.captionFraction * h);
    std::vector<std::uint8_t> still;
    still.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(bottom - top));
    for (int y = top; y < bottom; ++y) {
        for (int x = 0; x < w; ++x) {
            still.push_back(static_cast<std::uint8_t>(luma(reference->pixel(x, y))));
        }
    }
    const auto limit =
        static_cast<std::size_t>(params.changedFraction * static_cast<double>(still.size()));
    std::size_t run = 0; // frames in a row that have changed, up to i
    for (std::size_t i = from + 1; i < frames && i <= from + maxFrames; ++i) {
        const auto frame = reader.frame(i);
        std::size_t changed = 0;
        std::size_t k = 0;
        for (int y = top; y < bottom; ++y) {
            for (int x = 0; x < w; ++x, ++k) {
                if (std::abs(luma(frame->pixel(x, y)) - still[k]) > params.lumaStep) {
                    ++changed;
                }
            }
        }
        run = changed > limit ? run + 1 : 0;
        if (run >= std::max<std::size_t>(params.persistFrames, 1)) {
            return i + 1 - run;
        }
    }
    return std::nullopt;
}

} // namespace inertialab
