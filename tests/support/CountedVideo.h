#pragma once

#include "core/Time.h"
#include "core/video/VideoWriter.h"

#include <filesystem>
#include <vector>

namespace inertialab::test {

/// Writes a test video whose frame i carries i in its burned-in counter over a moving
/// gradient (so that frames differ the way camera pictures do). With `times` empty the video
/// runs at settings.framesPerSecond for `frames` frames; otherwise frame i is shown from
/// times[i] (variable frame rate).
void writeCountedVideo(const std::filesystem::path& file, const VideoWriter::Settings& settings,
                       int frames, const std::vector<TimeNs>& times = {});

} // namespace inertialab::test
