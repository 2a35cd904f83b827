#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace inertialab {

/// The body segments of the model: the thesis's ten tracked ones, plus head and feet, which are
/// carried by their parents (no node of their own).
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
};
constexpr std::size_t kSegmentCount = 13;

constexpr std::array<Segment, kSegmentCount> kAllSegments = {
    Segment::Pelvis,        Segment::Trunk,        Segment::Head,         Segment::RightUpperArm,
    Segment::RightLowerArm, Segment::LeftUpperArm, Segment::LeftLowerArm, Segment::RightThigh,
    Segment::RightCalf,     Segment::RightFoot,    Segment::LeftThigh,    Segment::LeftCalf,
    Segment::LeftFoot};

constexpr std::size_t index(Segment s)
{
    return static_cast<std::size_t>(s);
}

/// File and JSON spelling, e.g. "right_upper_arm".
std::string_view toKey(Segment segment);
std::optional<Segment> segmentFromKey(std::string_view key);

} // namespace inertialab
