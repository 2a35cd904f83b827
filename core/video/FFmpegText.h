#pragma once

#include <string>

namespace inertialab {

/// FFmpeg's words for one of its error codes (av_strerror), for error sentences.
std::string ffmpegErrorText(int errorCode);

/// FFmpeg logs to stderr by default; core reports problems as errors and warnings of its own,
/// so only FFmpeg's fatal messages are let through. Idempotent.
void quietFFmpegLog();

} // namespace inertialab
