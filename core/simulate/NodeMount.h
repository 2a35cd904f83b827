#pragma once

#include "core/body/BodyModel.h"
#include "core/io/BodyLocation.h"

#include <Eigen/Geometry>
#include <random>

namespace inertialab {

/// How a node sits on its segment: the mounting point (segment frame, m: mid-segment, on the skin
/// surface) and the rotation from the node's frame to the segment's frame.
struct NodeMount {
    BodyLocation location = BodyLocation::Waist;
    Segment segment = Segment::Pelvis;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
    Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity(); ///< node -> segment

    /// A plausible strap: the node's z axis out of the skin, its x axis along the segment
    /// (towards the proximal joint), perturbed by up to +-12 degrees about the skin normal and
    /// +-5 degrees in tilt; the back node is pitched `backPitchDeg` against the spine (thesis
    /// 6.3.2: the line of the back sensors is not parallel to the spine).
    static NodeMount strap(BodyLocation location, const BodyModel& model, std::mt19937_64& rng,
                           double backPitchDeg = 15.0);
};

} // namespace inertialab
