// SHIMMER CSV node data (core/io/ShimmerCsvReader): the strict parse and the one that leaves out
// a last line cut off mid-write.
#include "core/io/ShimmerCsvReader.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = "nodes/node1.csv";
    fuzz::expectSentence([&] { ShimmerCsvReader::parse(fuzz::text(data, size), file); }, file);
    std::int64_t cutOffLine = 0;
    fuzz::expectSentence(
        [&] { ShimmerCsvReader::parse(fuzz::text(data, size), file, &cutOffLine); }, file);
    return 0;
}
