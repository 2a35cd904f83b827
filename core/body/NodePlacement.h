#pragma once

#include "core/body/BodyModel.h"
#include "core/io/BodyLocation.h"

#include <Eigen/Geometry>

namespace inertialab {

/// Where a node is strapped by default (thesis Table 5.2, and the places of today's sets) and
/// how: the segment it drives, the skin it sits on, and its nominal axes: x along the segment
/// towards the proximal joint, z out of the skin (y completes the right-handed frame).
class NodePlacement {
public:
    /// The segment a location drives: a wrist node drives the forearm, sternum and back the
    /// trunk, pelvis (sacrum) and waist the pelvis.
    static Segment segmentOf(BodyLocation location);
    /// Outward skin normal at the strap, segment frame (waist and back: behind; arms: lateral;
    /// thighs and calves: in front).
    static Eigen::Vector3d skinNormal(BodyLocation location);
    /// Segment axis to skin at the strap, m.
    static double surfaceDepth(BodyLocation location);
    /// Where along the segment's axis the strap sits, 0 at the proximal joint: 0.5 (mid-segment)
    /// but for the sternum (0.8), head (0.6), wrists (0.9) and feet (0.4).
    static double alongSegment(BodyLocation location);
    /// On the skin at alongSegment(), segment frame, m.
    static Eigen::Vector3d mountPoint(BodyLocation location, const BodyModel& model);
    /// The nominal strap as a rotation from the node frame to the segment frame.
    static Eigen::Quaterniond nominalMount(BodyLocation location, const BodyModel& model);
};

} // namespace inertialab
