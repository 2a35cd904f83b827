// Recordings from any CSV logger (core/io/GenericCsvReader): the layout guessed from the bytes,
// then the rows read by it, as the reader registry does for a file it knows by no header.
#include "core/io/GenericCsvReader.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const std::filesystem::path file = "nodes/wrist_logger.csv";
    fuzz::expectSentence([&] { GenericCsvReader::parse(fuzz::text(data, size), file); }, file);
    return 0;
}
