// processing/mounting.json, the user's mounting corrections (core/body/MountingSettings).
#include "core/body/MountingSettings.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "mounting.json");
    fuzz::expectSentence([&] { MountingSettings::load(file); }, file);
    return 0;
}
