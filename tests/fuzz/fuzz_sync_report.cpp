// processing/sync.json, the synchronization report (core/sync/SyncReport).
#include "core/sync/SyncReport.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "sync.json");
    fuzz::expectSentence([&] { SyncReport::load(file); }, file);
    return 0;
}
