#pragma once

#include "core/body/BodyPose.h"
#include "core/io/SegmentLengths.h"

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// A joint or end point the ground truth reports positions of.
struct BodyPoint {
    std::string key;       ///< e.g. "right_knee"
    Segment segment;       ///< the segment it is fixed to
    Eigen::Vector3d local; ///< position in that segment's frame, m
};

/// The kinematic tree with the subject's lengths (thesis Table 5.3). Each segment's frame sits at
/// its proximal joint; in the neutral standing pose all frames are aligned with the earth frame
/// (x forward, y left, z up), limbs hang along -z and the trunk points along +z.
class BodyModel {
public:
    static constexpr double kHeadLength = 0.24;  ///< neck to crown, m (not in Table 5.3)
    static constexpr double kAnkleHeight = 0.08; ///< ankle above the floor when standing, m
    static constexpr double kFootLength = 0.20;  ///< ankle to toe along x, m

    explicit BodyModel(const SegmentLengths& lengths = {});

    const SegmentLengths& lengths() const { return lengths_; }
    std::optional<Segment> parent(Segment s) const { return parent_[index(s)]; }
    /// Proximal joint of `s` in its parent's frame (the root's is the origin).
    const Eigen::Vector3d& jointInParent(Segment s) const { return jointInParent_[index(s)]; }
    /// Proximal-to-distal vector of `s` in its own frame, m.
    const Eigen::Vector3d& axis(Segment s) const { return axis_[index(s)]; }
    /// Hip-centre height when standing in the neutral pose, m.
    double standingHipHeight() const;

    /// Positions (earth frame) of every segment's proximal joint for a pose.
    std::array<Eigen::Vector3d, kSegmentCount> jointPositions(const BodyPose& pose) const;
    /// A point fixed to a segment (segment frame, m) in the earth frame.
    Eigen::Vector3d pointPosition(const BodyPose& pose,
                                  const std::array<Eigen::Vector3d, kSegmentCount>& joints,
                                  Segment s, const Eigen::Vector3d& local) const;
    /// Joints and end points reported in the ground truth, in a fixed order.
    const std::vector<BodyPoint>& points() const { return points_; }

private:
    SegmentLengths lengths_;
    std::array<std::optional<Segment>, kSegmentCount> parent_{};
    std::array<Eigen::Vector3d, kSegmentCount> jointInParent_{};
    std::array<Eigen::Vector3d, kSegmentCount> axis_{};
    std::vector<BodyPoint> points_;
};

} // namespace inertialab
