// BROAD trials (core/io/BroadTrial), read from a file as `benchmark broad` reads them (libhdf5's
// default sec2 driver), but in this process: load()'s child process would hide the coverage.
#include "core/io/BroadTrial.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file =
        fuzz::writeInput(data, size, "01_undisturbed_slow_rotation_A.hdf5");
    fuzz::expectSentence([&] { BroadTrial::readInProcess(file); }, file);
    return 0;
}
