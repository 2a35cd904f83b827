#pragma once

#include "core/body/BodyModel.h"
#include "core/io/BvhFile.h"
#include "core/simulate/MotionSource.h"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// Real human motion from a BVH clip driving our body model. Each of our segments takes the
/// global rotation of a matching BVH joint (common skeletons' names: CMU, Mixamo-like, Poser /
/// DAZ), expressed in our earth frame (BVH y up, z forward -> our z up, x forward) and aligned so
/// that in the BVH's rest pose our segment points along the BVH bone. Frames are joined by a
/// uniform cubic B-spline (C2) on rotation vectors and the hip position; the hip path is scaled
/// by our leg length over the clip's, and the clip is turned about the vertical so that its
/// first frame faces +x (our earth frame's forward at the start). Like every recording of the
/// protocol, the session starts with the subject standing still in the neutral pose for
/// `leadInS`. Each repetition then moves into the clip's first pose over kBlendS (minimum
/// jerk) and holds it still for kSettleS, so that the clip starts from rest for every node
/// (the synchronizer pairs the nodes' motion starts, docs/synchronization.md); then it plays
/// the clip, holds its last pose for 1 s, comes back to standing over kBlendS and rests (the
/// protocol's 5 s between repetitions, 3 s after the last).
class BvhMotion : public MotionSource {
public:
    /// Time to move from standing into the clip's first pose (sitting, bending...), s.
    static constexpr double kBlendS = 2.5;
    /// Still in the clip's first pose before it plays, s: the clip then starts from rest for
    /// every node, a motion start the synchronizer can pair. Nodes that also move into the
    /// pose (its start is detected 0.3-0.5 s into the move) have a first start about 4.5 s,
    /// near two counter wraps, before those that do not; the synchronizer's closeness
    /// tie-break tells them apart (docs/synchronization.md).
    static constexpr double kSettleS = 2.5;

    /// Throws FormatError naming the file when a segment has no matching joint.
    static BvhMotion load(const std::filesystem::path& file, const BodyModel& model, double leadInS,
                          int repetitions = 1);
    BvhMotion(const BvhFile& bvh, const BodyModel& model, double leadInS, const std::string& name,
              int repetitions = 1);

    double duration() const override;
    BodyPose pose(double t) const override;
    std::vector<MotionPhase> phases() const override;
    std::string description() const override { return description_; }

    /// True when frame 0 was a converter's rest pose and was left out.
    bool skippedRestFrame() const { return skippedRestFrame_; }
    /// The BVH joint index driving each segment.
    const std::array<int, kSegmentCount>& mapping() const { return mapping_; }
    /// Which candidate names map to a segment, for docs and error messages.
    static const std::vector<std::string>& candidateNames(Segment s);
    /// The BVH-to-earth axis change (BVH y up, z forward).
    static Eigen::Matrix3d bvhToEarth();
    /// The turn about the vertical applied after bvhToEarth() so the clip starts facing +x.
    const Eigen::Quaterniond& facing() const { return facing_; }
    /// Session time of the clip's first frame in repetition `r` (from 0), s.
    double clipStart(int r = 0) const { return repetitionStart(r) + kBlendS + kSettleS; }
    /// The clip's length, first to last frame, s.
    double clipDuration() const;

private:
    std::array<int, kSegmentCount> mapping_{};
    std::vector<BodyPose> frames_; ///< our poses at the clip's frames
    double frameTime_ = 0.0;
    bool skippedRestFrame_ = false;
    double leadInS_ = 0.0;
    Eigen::Quaterniond facing_ = Eigen::Quaterniond::Identity();
    BodyPose standing_; ///< the neutral pose of the lead-in
    std::string description_;

    int repetitions_ = 1;

    BodyPose clipPose(double clipTime) const;
    double repetitionStart(int r) const;
    double repetitionLength() const; ///< into the pose, clip, hold, back, the 5-s rest
};

} // namespace inertialab
