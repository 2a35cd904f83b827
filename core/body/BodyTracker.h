#pragma once

#include "core/body/BodyModel.h"
#include "core/body/MountingCorrection.h"
#include "core/body/PoseTrack.h"
#include "core/io/BodyLocation.h"

#include <Eigen/Geometry>
#include <vector>

namespace inertialab {

/// One node's orientation track and what the standing window showed of it.
struct BodyTrackerNode {
    int id = 0;
    BodyLocation location = BodyLocation::Waist;
    const std::vector<Eigen::Quaterniond>* orientation = nullptr; ///< node to earth per sample
    Eigen::Vector3d gravityAtStanding = Eigen::Vector3d::UnitZ(); ///< node frame, while standing
    MountingCorrection correction;                                ///< the user's, degrees
};

struct BodyTrackerParams {
    RootMotion root = RootMotion::FixedHip;
    /// True: mounts from the standing window's gravity and the facing-forward assumption
    /// (MountingCalibration). False: the thesis's way, every node taken as strapped exactly
    /// as nominal and the segment as upright when the track starts (the tracks must then
    /// start at the nominal mount, not at gravity: 6.3.2's distortion).
    bool estimateMounting = true;
    /// Where every segment is taken to face forward (+x, no turn about its own axis): the
    /// heading alignment is read there. Any posture will do; the lead-in's is used.
    std::size_t headingSample = 0;
    /// Keep the headings consistent across the joints (JointHeadingCorrection).
    bool hingeHeading = true;
};

/// From node orientations to a moving body (ARCHITECTURE.md: BodyModel + mounting corrections
/// -> PoseTrack). Every track must have the same length.
class BodyTracker {
public:
    /// Node to segment per node, as `track` uses them (for the mounting panel and the tests).
    static std::vector<Eigen::Quaterniond> mounts(const BodyModel& model,
                                                  const std::vector<BodyTrackerNode>& nodes,
                                                  const BodyTrackerParams& params);
    /// Throws Error when tracks differ in length or two nodes drive the same segment.
    static PoseTrack track(const BodyModel& model, const std::vector<BodyTrackerNode>& nodes,
                           double rateHz, const BodyTrackerParams& params = {});
};

} // namespace inertialab
