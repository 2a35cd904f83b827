#include "core/video/FrameCounterStamp.h"

#include <algorithm>
#include <array>

namespace inertialab {
namespace {

struct Rect {
    int x, y, w, h; // in units of the stroke width
};

// Segments a..g of a digit 6 units wide and 11 tall, strokes 1 unit thick.
constexpr std::array<Rect, 7> kSegments = {{
    {1, 0, 4, 1},  // a: top
    {5, 1, 1, 4},  // b: upper right
    {5, 6, 1, 4},  // c: lower right
    {1, 10, 4, 1}, // d: bottom
    {0, 6, 1, 4},  // e: lower left
    {0, 1, 1, 4},  // f: upper left
    {1, 5, 4, 1},  // g: middle
}};

// Bit k set: segment k (a = bit 0) lit.
constexpr std::array<unsigned, 10> kPatterns = {
    0b0111111, 0b0000110, 0b1011011, 0b1001111, 0b1100110,
    0b1101101, 0b1111101, 0b0000111, 0b1111111, 0b1101111,
};

constexpr int kDigitPitch = 8; // units from one digit to the next
constexpr int kPadding = 2;    // units of black around the digits
constexpr int kMargin = 2;     // units from the picture's corner

int unitFor(int frameHeight)
{
    return std::max(3, frameHeight / 120);
}

void fill(VideoFrame& frame, int x0, int y0, int w, int h, std::uint8_t value)
{
    const int x1 = std::min(frame.width, x0 + w);
    const int y1 = std::min(frame.height, y0 + h);
    for (int y = std::max(0, y0); y < y1; ++y) {
        for (int x = std::max(0, x0); x < x1; ++x) {
            std::uint8_t* p = frame.pixel(x, y);
            p[0] = p[1] = p[2] = value;
        }
    }
}

// Mean luma of the stroke's middle third, 0..255.
double strokeBrightness(const VideoFrame& frame, int x0, int y0, int w, int h)
{
    const int cx0 = x0 + w / 3;
    const int cy0 = y0 + h / 3;
    const int cx1 = std::max(cx0 + 1, x0 + (2 * w) / 3);
    const int cy1 = std::max(cy0 + 1, y0 + (2 * h) / 3);
    double sum = 0.0;
    int n = 0;
    for (int y = cy0; y < cy1 && y < frame.height; ++y) {
        for (int x = cx0; x < cx1 && x < frame.width; ++x) {
            const std::uint8_t* p = frame.pixel(x, y);
            sum += 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
            ++n;
        }
    }
    return n > 0 ? sum / n : 0.0;
}

} // namespace

FrameCounterStamp::Box FrameCounterStamp::box(int frameWidth, int frameHeight)
{
    (void)frameWidth;
    const int u = unitFor(frameHeight);
    return {kMargin * u, kMargin * u, (kDigits * kDigitPitch - 2 + 2 * kPadding) * u,
            (11 + 2 * kPadding) * u};
}

void FrameCounterStamp::draw(VideoFrame& frame, int number)
{
    const int u = unitFor(frame.height);
    const Box b = box(frame.width, frame.height);
    fill(frame, b.x, b.y, b.width, b.height, 0);
    int value = ((number % 1000000) + 1000000) % 1000000;
    for (int d = kDigits - 1; d >= 0; --d) {
        const unsigned pattern = kPatterns[static_cast<std::size_t>(value % 10)];
        value /= 10;
        const int ox = b.x + (kPadding + d * kDigitPitch) * u;
        const int oy = b.y + kPadding * u;
        for (std::size_t s = 0; s < kSegments.size(); ++s) {
            if ((pattern >> s) & 1U) {
                const Rect& r = kSegments[s];
                fill(frame, ox + r.x * u, oy + r.y * u, r.w * u, r.h * u, 255);
            }
        }
    }
}

std::optional<int> FrameCounterStamp::read(const VideoFrame& frame)
{
    const int u = unitFor(frame.height);
    const Box b = box(frame.width, frame.height);
    if (b.x + b.width > frame.width || b.y + b.height > frame.height) {
        return std::nullopt;
    }
    int value = 0;
    for (int d = 0; d < kDigits; ++d) {
        const int ox = b.x + (kPadding + d * kDigitPitch) * u;
        const int oy = b.y + kPadding * u;
        unsigned pattern = 0;
        for (std::size_t s = 0; s < kSegments.size(); ++s) {
            const Rect& r = kSegments[s];
            const double level =
                strokeBrightness(frame, ox + r.x * u, oy + r.y * u, r.w * u, r.h * u);
            if (level > 170.0) {
                pattern |= 1U << s;
            } else if (level > 85.0) {
                return std::nullopt; // neither lit nor dark: not a counter
            }
        }
        const auto* hit = std::find(kPatterns.begin(), kPatterns.end(), pattern);
        if (hit == kPatterns.end()) {
            return std::nullopt;
        }
        value = value * 10 + static_cast<int>(hit - kPatterns.begin());
    }
    return value;
}

} // namespace inertialab
