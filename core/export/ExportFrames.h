#pragma once

#include "core/Time.h"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace inertialab {

/// The samples an export writes: those whose time (session ns) lies in `rangeS` (session
/// seconds, both ends included), as [first, last). All of them without a range. Throws Error
/// with a sentence for an empty series or a range not inside it (half a sample of slack).
std::pair<std::size_t, std::size_t>
exportFrames(const std::vector<TimeNs>& time,
             const std::optional<std::pair<double, double>>& rangeS);

} // namespace inertialab
