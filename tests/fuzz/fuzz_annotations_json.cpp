// processing/annotations.json (core/annotate/AnnotationFile).
#include "core/annotate/AnnotationFile.h"
#include "core/annotate/AnnotationSet.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "annotations.json");
    fuzz::expectSentence([&] { AnnotationFile::load(file); }, file);
    return 0;
}
