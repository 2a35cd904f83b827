// processing/settings.json, a session's processing choices (core/pipeline/ProcessingSettings).
#include "core/pipeline/ProcessingSettings.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "settings.json");
    fuzz::expectSentence([&] { ProcessingSettings::load(file); }, file);
    return 0;
}
