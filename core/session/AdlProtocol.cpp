#include "core/session/AdlProtocol.h"

#include <stdexcept>

namespace inertialab {

std::string AdlProtocol::name(int adl)
{
    static constexpr const char* kSequence =
        "the full sequence: stand, lie down, stand up, sit, tie shoes, stand up, walk, pick up, "
        "reach forward, reach upward, stool";
    static const char* const kNames[kCount] = {
        "lying to standing up",
        "standing to sitting",
        "sitting, then bending to tie the shoes",
        "walking forward, turning around, walking back",
        "bending to pick up a ball",
        "reaching forward with the right hand",
        "reaching upward with the right hand",
        "stepping on a stool, holding 5 s, stepping down",
        "climbing 11 stairs, turning, holding 5 s, stepping down and turning",
        kSequence};
    if (adl < 1 || adl > kCount) {
        throw std::out_of_range("ADL numbers are 1 to 10");
    }
    return kNames[adl - 1];
}

} // namespace inertialab
