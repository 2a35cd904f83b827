// Motion-capture BVH clips as `simulate --bvh` reads them (core/simulate/BvhMotion, through
// core/io/BvhFile): the thesis's body driven by the clip, posed at its start, middle and end.
#include "core/body/BodyModel.h"
#include "core/simulate/BvhMotion.h"
#include "tests/fuzz/FuzzInput.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace inertialab;
    const auto file = fuzz::writeInput(data, size, "walk.bvh");
    fuzz::expectSentence(
        [&] {
            const BvhMotion motion = BvhMotion::load(file, BodyModel(), 1.0);
            const double end = motion.duration();
            for (const double t : {0.0, end / 2, end}) {
                (void)motion.pose(t);
            }
        },
        file);
    return 0;
}
