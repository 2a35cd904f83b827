#include "core/io/BodyLocation.h"

#include <algorithm>

namespace inertialab {

std::string_view toKey(BodyLocation location)
{
    switch (location) {
    case BodyLocation::RightThigh: return "right_thigh";
    case BodyLocation::RightUpperArm: return "right_upper_arm";
    case BodyLocation::LeftLowerArm: return "left_lower_arm";
    case BodyLocation::LeftThigh: return "left_thigh";
    case BodyLocation::RightLowerArm: return "right_lower_arm";
    case BodyLocation::Waist: return "waist";
    case BodyLocation::LeftUpperArm: return "left_upper_arm";
    case BodyLocation::RightCalf: return "right_calf";
    case BodyLocation::Back: return "back";
    case BodyLocation::LeftCalf: return "left_calf";
    case BodyLocation::Head: return "head";
    case BodyLocation::Sternum: return "sternum";
    case BodyLocation::Pelvis: return "pelvis";
    case BodyLocation::RightFoot: return "right_foot";
    case BodyLocation::LeftFoot: return "left_foot";
    case BodyLocation::RightWrist: return "right_wrist";
    case BodyLocation::LeftWrist: return "left_wrist";
    case BodyLocation::RightHand: return "right_hand";
    case BodyLocation::LeftHand: return "left_hand";
    }
    return "unknown";
}

std::string toLabel(BodyLocation location)
{
    std::string label(toKey(location));
    std::replace(label.begin(), label.end(), '_', ' ');
    return label;
}

std::optional<BodyLocation> bodyLocationFromKey(std::string_view key)
{
    for (BodyLocation location : kAllBodyLocations) {
        if (toKey(location) == key) {
            return location;
        }
    }
    return std::nullopt;
}

std::string allBodyLocationKeys()
{
    std::string keys;
    for (BodyLocation location : kAllBodyLocations) {
        keys += (keys.empty() ? "" : ", ") + std::string(toKey(location));
    }
    return keys;
}

} // namespace inertialab
