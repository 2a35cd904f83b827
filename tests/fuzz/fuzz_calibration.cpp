// A node's calibration file (core/calibration/NodeCalibration), read from disk as sessions
// read it.
#include "core/calibration/NodeCalibration.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "node1.json");
    fuzz::expectSentence([&] { NodeCalibration::load(file); }, file);
    return 0;
}
