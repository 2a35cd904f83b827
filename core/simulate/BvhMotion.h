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
/// by our leg length over the clip's. The clip is preceded by `leadInS` and followed by 3 s of
/// holding its first and last poses.
class BvhMotion : public MotionSource {
public:
    /// Throws FormatError naming the file when a segment has no matching joint.
    static BvhMotion load(const std::filesystem::path& file, const BodyModel& model,
                          double leadInS);
    BvhMotion(const BvhFile& bvh, const BodyModel& model, double leadInS, const std::string& name);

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

private:
    std::array<int, kSegmentCount> mapping_{};
    std::vector<BodyPose> frames_; ///< our poses at the clip's frames
    double frameTime_ = 0.0;
    bool skippedRestFrame_ = false;
    double leadInS_ = 0.0;
    std::string description_;
};

} // namespace inertialab
