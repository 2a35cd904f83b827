#pragma once

#include <string>

namespace inertialab {

/// The thesis's protocol of activities of daily living (chapter 4): the ten ADLs, how often
/// each is repeated, and how a loss of balance is named among the ground truth's phases. What
/// the simulator acts out, the annotation vocabulary offers and the analyses expect, kept here
/// so that none of them depends on another for it.
struct AdlProtocol {
    static constexpr int kCount = 10;
    /// Each of ADLs 1-9 is done this many times; ADL 10 is the whole sequence once.
    static constexpr int kRepetitions = 5;
    /// Phases of a loss of balance are "<prefix>: <kind>: <what>" (docs/simulator.md).
    static constexpr const char* kNearFallPrefix = "near-fall";
    static constexpr const char* kFallPrefix = "fall";

    /// What ADL `adl` (1-10) is, in a few words. Throws std::out_of_range outside 1-10.
    static std::string name(int adl);
};

} // namespace inertialab
