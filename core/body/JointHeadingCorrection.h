#pragma once

#include "core/body/BodyPose.h"

#include <array>
#include <vector>

namespace inertialab {

/// One joint whose two segments' headings are held together: both segments' views of the joint's
/// flexion axis (the model's lateral y at the knees, elbows, hips and back; x at the wrists, whose
/// palms face the thighs) are taken to lie in one vertical plane, exactly at a hinge, on average
/// over tauS at a ball joint or the two-axis wrist.
struct HeadingLink {
    Segment proximal;
    Segment distal; ///< the one turned
    double tauS;    ///< zero-phase low-pass of the heading offset, s
    Eigen::Vector3d axis = Eigen::Vector3d::UnitY(); ///< flexion axis, both segments' frames
};

/// Keeps segment headings consistent without a magnetometer (docs/body.md). Each node's heading
/// drifts on its own (a 1 % gyro scale error makes a degree of every 100-degree turn). Across a
/// hinge (knee, elbow) the flexion axis is one line seen from both segments, so the horizontal
/// angle between the two views is the distal segment's heading error against the proximal one.
/// Across the hip and the lower back the segments may turn against each other, but in daily
/// activities they do not stay turned, so the same angle, averaged over a minute, is drift.
/// Each offset is weighted by how horizontal the axis is (a vertical axis says nothing about
/// heading), low-passed forwards and backwards, measured from its value at the reference frame
/// (where the heading alignment made every segment face forward: what is left there is the
/// mounts' own turn about the segments' axes) and taken out by turning the distal segment
/// about earth z. Our own design after the kinematic-constraint idea of Laidig, Weygers, Seel
/// et al. (EMBC 2019); no code copied.
class JointHeadingCorrection {
public:
    /// Pelvis to trunk and thighs first (60 s), then knees and elbows (10 s), then wrists
    /// (10 s), so that a calf follows its corrected thigh and a hand its corrected forearm.
    static const std::array<HeadingLink, 9>& links();

    /// Corrects every link whose two segments are both tracked. Carried segments (head, feet,
    /// hands)
    /// must be set again afterwards.
    static void apply(std::vector<BodyPose>& poses, const std::array<bool, kSegmentCount>& tracked,
                      double rateHz, std::size_t referenceFrame);
};

} // namespace inertialab
