#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace inertialab {

/// Where a node is strapped. The first ten are the thesis's Table 5.2, in the order of its sensor
/// numbers #1..#10; the others are where today's clinical and commercial sets put theirs (APDM's
/// sternum, lumbar and feet, a watch's wrists, Xsens's head, hands and feet).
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
    Head,
    Sternum,
    Pelvis, ///< over the sacrum
    RightFoot,
    LeftFoot,
    RightWrist, ///< on the forearm, just above the wrist
    LeftWrist,
    RightHand, ///< on the back of the hand
    LeftHand,
};

/// The thesis's ten (Table 5.2), which the simulator straps by default.
constexpr std::array<BodyLocation, 10> kThesisBodyLocations = {
    BodyLocation::RightThigh,   BodyLocation::RightUpperArm, BodyLocation::LeftLowerArm,
    BodyLocation::LeftThigh,    BodyLocation::RightLowerArm, BodyLocation::Waist,
    BodyLocation::LeftUpperArm, BodyLocation::RightCalf,     BodyLocation::Back,
    BodyLocation::LeftCalf};

/// The common clinical set of seven: sacrum, thighs, shanks and feet.
constexpr std::array<BodyLocation, 7> kLowerBodyLocations = {
    BodyLocation::Pelvis,    BodyLocation::RightThigh, BodyLocation::LeftThigh,
    BodyLocation::RightCalf, BodyLocation::LeftCalf,   BodyLocation::RightFoot,
    BodyLocation::LeftFoot};

/// One node on every segment of the body model: Xsens MVN's 17 without its shoulder nodes.
constexpr std::array<BodyLocation, 15> kFullBodyLocations = {
    BodyLocation::Pelvis,        BodyLocation::Sternum,       BodyLocation::Head,
    BodyLocation::RightUpperArm, BodyLocation::RightLowerArm, BodyLocation::RightHand,
    BodyLocation::LeftUpperArm,  BodyLocation::LeftLowerArm,  BodyLocation::LeftHand,
    BodyLocation::RightThigh,    BodyLocation::RightCalf,     BodyLocation::RightFoot,
    BodyLocation::LeftThigh,     BodyLocation::LeftCalf,      BodyLocation::LeftFoot};

constexpr std::array<BodyLocation, 19> kAllBodyLocations = {
    BodyLocation::RightThigh,   BodyLocation::RightUpperArm, BodyLocation::LeftLowerArm,
    BodyLocation::LeftThigh,    BodyLocation::RightLowerArm, BodyLocation::Waist,
    BodyLocation::LeftUpperArm, BodyLocation::RightCalf,     BodyLocation::Back,
    BodyLocation::LeftCalf,     BodyLocation::Head,          BodyLocation::Sternum,
    BodyLocation::Pelvis,       BodyLocation::RightFoot,     BodyLocation::LeftFoot,
    BodyLocation::RightWrist,   BodyLocation::LeftWrist,     BodyLocation::RightHand,
    BodyLocation::LeftHand};

/// The manifest's spelling, e.g. "right_thigh".
std::string_view toKey(BodyLocation location);
/// For people, e.g. "right thigh".
std::string toLabel(BodyLocation location);
std::optional<BodyLocation> bodyLocationFromKey(std::string_view key);
/// The thesis's sensor number (Table 5.2) for one of its ten locations; 0 for the others.
constexpr int thesisSensorNumber(BodyLocation location)
{
    const int n = static_cast<int>(location);
    return n <= 10 ? n : 0;
}
/// "right_thigh, right_upper_arm, ..." for error messages.
std::string allBodyLocationKeys();

} // namespace inertialab
