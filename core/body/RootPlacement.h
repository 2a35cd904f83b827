#pragma once

#include "core/body/BodyModel.h"
#include "core/body/PoseTrack.h"

#include <vector>

namespace inertialab {

/// Where the hip centre is, frame by frame, once the segments' orientations are known
/// (docs/body.md, "Root motion").
class RootPlacement {
public:
    /// Sets every pose's root (frames at `rateHz`). The first frame stands with the hip centre at
    /// the standing height above the origin.
    static void apply(const BodyModel& model, RootMotion motion, std::vector<BodyPose>& poses,
                      double rateHz = 50.0);
};

} // namespace inertialab
