// Movella DOT CSV exports (core/io/XsensDotReader).
#include "core/io/XsensDotReader.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = "nodes/LeftFoot_20240301_101500.csv";
    fuzz::expectSentence([&] { XsensDotReader::parse(fuzz::text(data, size), file); }, file);
    return 0;
}
