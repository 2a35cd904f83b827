#pragma once

#include <span>

namespace inertialab {

/// A subject's body segment lengths in metres. Defaults are subject #1 of the thesis (Table 5.3).
struct SegmentLengths {
    double shoulderWidth = 0.39;
    double hipWidth = 0.28;
    double rightUpperArm = 0.30;
    double leftUpperArm = 0.30;
    double rightLowerArm = 0.28;
    double leftLowerArm = 0.28;
    double rightThigh = 0.38;
    double leftThigh = 0.38;
    double rightCalf = 0.425;
    double leftCalf = 0.43;
    double trunk = 0.53;     ///< upper chest to waist (points 6-13)
    double hipHeight = 0.06; ///< waist to hip (points 13-14)
    /// Wrist to fingertips; not in Table 5.3: Drillis and Contini's 0.108 H at its 1.75 m.
    double rightHand = 0.19;
    double leftHand = 0.19;

    /// Lengths from standing height by Drillis and Contini's ratios, as Winter tabulates them
    /// (docs/body.md); for a subject nobody measured. `heightM` in metres.
    static SegmentLengths fromHeight(double heightM);

    /// One length's name in session.json (`subject.segment_lengths_cm`, where each is optional
    /// and defaults as above) and its member.
    struct Field {
        const char* key; ///< e.g. "right_upper_arm"
        double SegmentLengths::*member;
    };
    static std::span<const Field> fields();
};

} // namespace inertialab
