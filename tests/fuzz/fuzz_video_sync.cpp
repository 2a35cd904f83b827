// processing/video-sync.json, the user's video offsets (core/video/VideoSyncSettings).
#include "core/video/VideoSyncSettings.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "video-sync.json");
    fuzz::expectSentence([&] { VideoSyncSettings::load(file); }, file);
    return 0;
}
