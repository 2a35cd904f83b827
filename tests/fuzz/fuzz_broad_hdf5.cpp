// BROAD trials (core/io/BroadTrial), read from a file as `benchmark broad` reads them (libhdf5's
// default sec2 driver); the in-memory core driver it used before sized its buffers from the
// file's claims and ran out of memory where the file on disk did not.
#include "core/io/BroadTrial.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file =
        fuzz::writeInput(data, size, "01_undisturbed_slow_rotation_A.hdf5");
    fuzz::expectSentence([&] { BroadTrial::load(file); }, file);
    return 0;
}
