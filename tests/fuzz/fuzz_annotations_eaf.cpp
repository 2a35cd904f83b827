// ELAN .eaf annotation documents (core/annotate/ElanFile).
#include "core/annotate/AnnotationSet.h"
#include "core/annotate/ElanFile.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "annotations.eaf");
    fuzz::expectSentence(
        [&] {
            AnnotationSet set;
            ElanFile::read(file, set);
        },
        file);
    return 0;
}
