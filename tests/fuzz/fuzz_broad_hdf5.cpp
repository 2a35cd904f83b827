// BROAD trials (core/io/BroadTrial), an HDF5 file image opened in memory.
#include "core/io/BroadTrial.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = "data/hdf5/01_undisturbed_slow_rotation_A.hdf5";
    fuzz::expectSentence([&] { BroadTrial::fromImage(fuzz::text(data, size), file); }, file);
    return 0;
}
