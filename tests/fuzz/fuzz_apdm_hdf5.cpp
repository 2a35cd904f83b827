// APDM Opal files (core/io/ApdmReader), read from a file as a session reads them, but in this
// process: readAll()'s child process would hide the coverage.
#include "core/io/ApdmReader.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = fuzz::writeInput(data, size, "opals.h5");
    fuzz::expectSentence([&] { ApdmReader::readInProcess(file); }, file);
    return 0;
}
