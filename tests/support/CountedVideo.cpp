#include "tests/support/CountedVideo.h"

#include "core/video/FrameCounterStamp.h"

namespace inertialab::test {

void writeCountedVideo(const std::filesystem::path& file, const VideoWriter::Settings& settings,
                       int frames, const std::vector<TimeNs>& times)
{
    VideoWriter writer(file, settings);
    VideoFrame frame(settings.width, settings.height);
    for (int i = 0; i < frames; ++i) {
        for (int y = 0; y < frame.height; ++y) {
            for (int x = 0; x < frame.width; ++x) {
                std::uint8_t* p = frame.pixel(x, y);
                p[0] = static_cast<std::uint8_t>((x + 3 * i) & 0xFF);
                p[1] = static_cast<std::uint8_t>((y + i) & 0xFF);
                p[2] = static_cast<std::uint8_t>(((x + y) / 2) & 0xFF);
            }
        }
        FrameCounterStamp::draw(frame, i);
        if (times.empty()) {
            writer.write(frame);
        } else {
            writer.write(frame, times[static_cast<std::size_t>(i)]);
        }
    }
    writer.finish();
}

} // namespace inertialab::test
