#include "core/io/SegmentLengths.h"

#include <array>

namespace inertialab {
namespace {

constexpr std::array<SegmentLengths::Field, 14> kFields = {{
    {"shoulder_width", &SegmentLengths::shoulderWidth},
    {"hip_width", &SegmentLengths::hipWidth},
    {"right_upper_arm", &SegmentLengths::rightUpperArm},
    {"left_upper_arm", &SegmentLengths::leftUpperArm},
    {"right_lower_arm", &SegmentLengths::rightLowerArm},
    {"left_lower_arm", &SegmentLengths::leftLowerArm},
    {"right_thigh", &SegmentLengths::rightThigh},
    {"left_thigh", &SegmentLengths::leftThigh},
    {"right_calf", &SegmentLengths::rightCalf},
    {"left_calf", &SegmentLengths::leftCalf},
    {"trunk", &SegmentLengths::trunk},
    {"hip_height", &SegmentLengths::hipHeight},
    {"right_hand", &SegmentLengths::rightHand},
    {"left_hand", &SegmentLengths::leftHand},
}};

} // namespace

SegmentLengths SegmentLengths::fromHeight(double heightM)
{
    // Shares of standing height H (Drillis & Contini 1966, in Winter, Biomechanics and Motor
    // Control of Human Movement, 4th ed., fig. 4.1): shoulder 0.818 H, greater trochanter
    // 0.530 H, knee 0.285 H, ankle 0.039 H above the floor; upper arm 0.186 H, forearm 0.146 H,
    // hand (wrist to fingertips) 0.108 H.
    // The model's widths are between joint centres, inside Winter's body breadths (shoulders
    // 0.259 H, hips 0.191 H): 0.225 H and 0.16 H, which give Table 5.3's 39 and 28 cm at
    // 1.75 m. The trunk spans shoulder to hip, 0.288 H, split as Table 5.3 splits its 59 cm:
    // 53 to the waist, 6 from waist to hip.
    constexpr double kShoulderToHip = 0.818 - 0.530;
    SegmentLengths l;
    l.shoulderWidth = 0.225 * heightM;
    l.hipWidth = 0.16 * heightM;
    l.rightUpperArm = l.leftUpperArm = 0.186 * heightM;
    l.rightLowerArm = l.leftLowerArm = 0.146 * heightM;
    l.rightHand = l.leftHand = 0.108 * heightM;
    l.rightThigh = l.leftThigh = (0.530 - 0.285) * heightM;
    l.rightCalf = l.leftCalf = (0.285 - 0.039) * heightM;
    l.trunk = kShoulderToHip * (53.0 / 59.0) * heightM;
    l.hipHeight = kShoulderToHip * (6.0 / 59.0) * heightM;
    return l;
}

std::span<const SegmentLengths::Field> SegmentLengths::fields()
{
    return kFields;
}

} // namespace inertialab
