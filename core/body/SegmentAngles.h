#pragma once

#include "core/body/BodyModel.h"
#include "core/body/BodyPose.h"
#include "core/body/Segment.h"

#include <vector>

namespace inertialab {

/// Angles of one segment through a recording, in degrees per frame: what the workbench plots
/// beside the avatar and exports can write.
struct SegmentAngles {
    /// The segment's long axis from the vertical: from straight up for the trunk, pelvis and
    /// head, from straight down for the limbs, which hang (0 deg standing upright). 0-180.
    static std::vector<double> inclinationDeg(const std::vector<BodyPose>& poses,
                                              const BodyModel& model, Segment s);
    /// The rotation between the segment's orientations in two tracks (the estimator against a
    /// comparison or the truth), 0-180, over the frames both have.
    static std::vector<double> differenceDeg(const std::vector<BodyPose>& a,
                                             const std::vector<BodyPose>& b, Segment s);
};

} // namespace inertialab
