#include "core/body/Segment.h"

namespace inertialab {

std::string_view toKey(Segment segment)
{
    switch (segment) {
    case Segment::Pelvis: return "pelvis";
    case Segment::Trunk: return "trunk";
    case Segment::Head: return "head";
    case Segment::RightUpperArm: return "right_upper_arm";
    case Segment::RightLowerArm: return "right_lower_arm";
    case Segment::LeftUpperArm: return "left_upper_arm";
    case Segment::LeftLowerArm: return "left_lower_arm";
    case Segment::RightThigh: return "right_thigh";
    case Segment::RightCalf: return "right_calf";
    case Segment::RightFoot: return "right_foot";
    case Segment::LeftThigh: return "left_thigh";
    case Segment::LeftCalf: return "left_calf";
    case Segment::LeftFoot: return "left_foot";
    case Segment::RightHand: return "right_hand";
    case Segment::LeftHand: return "left_hand";
    }
    return "unknown";
}

std::optional<Segment> segmentFromKey(std::string_view key)
{
    for (Segment s : kAllSegments) {
        if (toKey(s) == key) {
            return s;
        }
    }
    return std::nullopt;
}

} // namespace inertialab
