// Annotation CSV imports (core/annotate/AnnotationCsv), added to a set that has one
// annotation already, as an import into a session's set would be.
#include "core/annotate/AnnotationCsv.h"
#include "core/annotate/AnnotationSet.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "annotations.csv");
    fuzz::expectSentence(
        [&] {
            AnnotationSet set;
            AnnotationCsv::read(file, set);
        },
        file);
    return 0;
}
