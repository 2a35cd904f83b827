// Shimmer Consensys exports (core/io/ConsensysReader).
#include "core/io/ConsensysReader.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = "nodes/node1_Session1_Calibrated.csv";
    fuzz::expectSentence([&] { ConsensysReader::parse(fuzz::text(data, size), file); }, file);
    return 0;
}
