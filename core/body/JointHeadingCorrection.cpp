#include "core/body/JointHeadingCorrection.h"

#include "core/orientation/ButterworthLowPass.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

const std::array<HeadingLink, 9>& JointHeadingCorrection::links()
{
    static const std::array<HeadingLink, 9> kLinks = {{
        {Segment::Pelvis, Segment::Trunk, 60.0},
        {Segment::Pelvis, Segment::RightThigh, 60.0},
        {Segment::Pelvis, Segment::LeftThigh, 60.0},
        {Segment::RightThigh, Segment::RightCalf, 10.0},
        {Segment::LeftThigh, Segment::LeftCalf, 10.0},
        {Segment::RightUpperArm, Segment::RightLowerArm, 10.0},
        {Segment::LeftUpperArm, Segment::LeftLowerArm, 10.0},
        {Segment::RightLowerArm, Segment::RightHand, 10.0, Eigen::Vector3d::UnitX()},
        {Segment::LeftLowerArm, Segment::LeftHand, 10.0, Eigen::Vector3d::UnitX()},
    }};
    return kLinks;
}

void JointHeadingCorrection::apply(std::vector<BodyPose>& poses,
                                   const std::array<bool, kSegmentCount>& tracked, double rateHz,
                                   std::size_t referenceFrame)
{
    const std::size_t n = poses.size();
    if (n == 0) {
        return;
    }
    const std::size_t reference = std::min(referenceFrame, n - 1);
    std::vector<Eigen::Vector2d> offset(n);
    for (const HeadingLink& link : links()) {
        if (!tracked[index(link.proximal)] || !tracked[index(link.distal)]) {
            continue;
        }
        // Per frame, the angle from the distal's horizontal view of the axis to the
        // proximal's, as a phasor whose length (the product of the views' lengths) weighs it.
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Vector3d p = poses[i][link.proximal] * link.axis;
            const Eigen::Vector3d d = poses[i][link.distal] * link.axis;
            offset[i] = {d.x() * p.x() + d.y() * p.y(), d.x() * p.y() - d.y() * p.x()};
        }
        ButterworthLowPass<Eigen::Vector2d>(link.tauS, 1.0 / rateHz).filterForwardBackward(offset);
        const double at = std::atan2(offset[reference].y(), offset[reference].x());
        for (std::size_t i = 0; i < n; ++i) {
            if (offset[i].norm() < 1e-6) {
                continue; // the axis stood vertical for a long while: nothing to go by
            }
            const double turn = std::atan2(offset[i].y(), offset[i].x()) - at;
            poses[i][link.distal] =
                (Eigen::Quaterniond(Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ())) *
                 poses[i][link.distal])
                    .normalized();
        }
    }
}

} // namespace inertialab
