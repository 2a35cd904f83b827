#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace inertialab {

/// Where a node is strapped, per the thesis's Table 5.2. The enumerator order follows the thesis's
/// sensor numbers #1..#10.
enum class BodyLocation {
    RightThigh = 1,
    RightUpperArm,
    LeftLowerArm,
    LeftThigh,
    RightLowerArm,
    Waist,
    LeftUpperArm,
    RightCalf,
    Back,
    LeftCalf,
};

constexpr std::array<BodyLocation, 10> kAllBodyLocations = {
    BodyLocation::RightThigh,   BodyLocation::RightUpperArm, BodyLocation::LeftLowerArm,
    BodyLocation::LeftThigh,    BodyLocation::RightLowerArm, BodyLocation::Waist,
    BodyLocation::LeftUpperArm, BodyLocation::RightCalf,     BodyLocation::Back,
    BodyLocation::LeftCalf};

/// The manifest's spelling, e.g. "right_thigh".
std::string_view toKey(BodyLocation location);
/// For people, e.g. "right thigh".
std::string toLabel(BodyLocation location);
std::optional<BodyLocation> bodyLocationFromKey(std::string_view key);
/// The thesis's sensor number (Table 5.2) for the location.
constexpr int thesisSensorNumber(BodyLocation location)
{
    return static_cast<int>(location);
}
/// "right_thigh, right_upper_arm, ..." for error messages.
std::string allBodyLocationKeys();

} // namespace inertialab
