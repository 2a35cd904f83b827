#pragma once

#include "core/body/BodyModel.h"
#include "core/io/BodyLocation.h"

#include <Eigen/Geometry>

namespace inertialab {

/// Sensor-to-segment alignment from a still standing window (docs/body.md). In
/// the neutral standing pose every segment frame is the earth frame (x forward, z up), so
/// gravity measured by a node tells how it is tilted on its segment; the rotation about the
/// vertical, which gravity cannot see, comes from the nominal strap (Table 5.2, x along the
/// segment, z out of the skin) and the assumption that the subject faces forward.
class MountingCalibration {
public:
    /// Node to segment: the nominal strap, tilted by the smallest rotation that makes the
    /// segment's z axis point along the gravity the node measured while standing (node frame,
    /// any length). The back node's pitch against the spine (thesis 6.3.2) is such a tilt.
    static Eigen::Quaterniond fromStanding(BodyLocation location,
                                           const Eigen::Vector3d& gravityInNode,
                                           const BodyModel& model);
    /// The rotation about earth z that turns the segment to face forward (+x) at the standing
    /// orientation: `nodeAtStanding` (node to the estimator's earth frame, whose heading is
    /// arbitrary) times the inverse mount.
    static Eigen::Quaterniond headingAlignment(const Eigen::Quaterniond& nodeAtStanding,
                                               const Eigen::Quaterniond& mount);
    /// The part of q that turns about earth z (swing-twist decomposition).
    static Eigen::Quaterniond headingOf(const Eigen::Quaterniond& q);
};

} // namespace inertialab
