#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace inertialab {

/// The body segments of the model: the thesis's ten, plus head, feet and hands, which are carried
/// by their parents where no node is on them. The hands came last, so that the first thirteen
/// keep their numbers (and older ground truth its columns).
enum class Segment : std::size_t {
    Pelvis,
    Trunk,
    Head,
    RightUpperArm,
    RightLowerArm,
    LeftUpperArm,
    LeftLowerArm,
    RightThigh,
    RightCalf,
    RightFoot,
    LeftThigh,
    LeftCalf,
    LeftFoot,
    RightHand,
    LeftHand,
};
constexpr std::size_t kSegmentCount = 15;

constexpr std::array<Segment, kSegmentCount> kAllSegments = {
    Segment::Pelvis,        Segment::Trunk,        Segment::Head,         Segment::RightUpperArm,
    Segment::RightLowerArm, Segment::LeftUpperArm, Segment::LeftLowerArm, Segment::RightThigh,
    Segment::RightCalf,     Segment::RightFoot,    Segment::LeftThigh,    Segment::LeftCalf,
    Segment::LeftFoot,      Segment::RightHand,    Segment::LeftHand};

constexpr std::size_t index(Segment s)
{
    return static_cast<std::size_t>(s);
}

/// File and JSON spelling, e.g. "right_upper_arm".
std::string_view toKey(Segment segment);
std::optional<Segment> segmentFromKey(std::string_view key);

} // namespace inertialab
