// Cached orientation tracks (core/pipeline/CacheFile): any bytes are a miss or the tracks,
// never an exception.
#include "core/pipeline/CacheFile.h"
#include "tests/fuzz/FuzzInput.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "tracks.bin");
    try {
        (void)CacheFile::read(file, "fuzz");
    } catch (...) {
        std::abort();
    }
    return 0;
}
