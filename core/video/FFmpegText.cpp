#include "core/video/FFmpegText.h"

#include <mutex>

extern "C" {
#include <libavutil/error.h>
#include <libavutil/log.h>
}

#include <array>

namespace inertialab {

std::string ffmpegErrorText(int errorCode)
{
    std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
    if (av_strerror(errorCode, text.data(), text.size()) < 0) {
        return "FFmpeg error " + std::to_string(errorCode);
    }
    return text.data();
}

void quietFFmpegLog()
{
    // Once: readers open on other threads than writers (clip export).
    static std::once_flag quiet;
    std::call_once(quiet, [] { av_log_set_level(AV_LOG_FATAL); });
}

} // namespace inertialab
