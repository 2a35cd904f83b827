#pragma once

#include "core/io/BodyLocation.h"

#include <optional>
#include <string_view>

namespace inertialab {

/// The body location a recording's own label names, in the spellings of today's systems:
/// APDM's ("Left Foot", "Right Lower Leg", "Lumbar", "Sternum"), Xsens's ("RightUpperLeg",
/// "T8", "LeftForeArm"), Shimmer's and people's ("l_thigh", "R shank", "wrist left"). Empty
/// when it names none, or a place with no node of ours (a hand, a shoulder). For proposals
/// only: the user decides (docs/session-format.md).
std::optional<BodyLocation> bodyLocationFromLabel(std::string_view label);

} // namespace inertialab
