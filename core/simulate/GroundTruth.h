#pragma once

#include "core/body/Segment.h"
#include "core/io/BodyLocation.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

/// What the simulator knows about one node (truth.json, docs/simulator.md).
/// A labelled stretch of the simulated motion (truth.json "phases"), session time in s.
struct GroundTruthPhase {
    std::string label;
    double beginS = 0.0;
    double endS = 0.0;
};

struct GroundTruthNode {
    int id = 0;
    BodyLocation location = BodyLocation::Waist;
    Segment segment = Segment::Pelvis;
    double startTimeS = 0.0; ///< session time of its first sample
    double clockPpm = 0.0;   ///< its crystal's error (0: exact)
    Eigen::Quaterniond mountRotation = Eigen::Quaterniond::Identity(); ///< node to segment
};

/// A simulated session's ground_truth/ folder: truth.json and the segment orientations of
/// segments.csv, one frame per sample period from session time 0.
class GroundTruth {
public:
    /// Throws FormatError naming the file (and line) that is missing or not as written by the
    /// simulator.
    static GroundTruth load(const std::filesystem::path& sessionFolder);
    /// True when the folder has ground_truth/truth.json.
    static bool existsIn(const std::filesystem::path& sessionFolder);

    double rateHz() const { return rateHz_; }
    std::size_t frames() const { return segments_.size() / kSegmentCount; }
    const std::vector<GroundTruthNode>& nodes() const { return nodes_; }
    /// What the body was doing, in time order (older files may have none).
    const std::vector<GroundTruthPhase>& phases() const { return phases_; }
    /// nullptr when no node has that id.
    const GroundTruthNode* node(int id) const;
    /// Segment to earth (z up) at a frame.
    const Eigen::Quaterniond& segment(Segment s, std::size_t frame) const
    {
        return segments_[frame * kSegmentCount + index(s)];
    }
    /// Node to earth at a frame: the segment's orientation times the node's mounting.
    Eigen::Quaterniond nodeOrientation(const GroundTruthNode& n, std::size_t frame) const
    {
        return segment(n.segment, frame) * n.mountRotation;
    }
    /// The same at a session time between frames (s, held at the ends), by slerp.
    Eigen::Quaterniond nodeOrientationAt(const GroundTruthNode& n, double timeS) const
    {
        return segmentAt(n.segment, timeS) * n.mountRotation;
    }
    /// Segment to earth at a session time between frames (s, held at the ends), by slerp.
    Eigen::Quaterniond segmentAt(Segment s, double timeS) const;
    /// The hip centre (joints.csv, earth frame, m) at a session time, linear between frames and
    /// held at the ends; the origin when the folder has no joints.csv.
    Eigen::Vector3d rootAt(double timeS) const;

private:
    void loadRoots(const std::filesystem::path& csvFile);

    double rateHz_ = 50.0;
    std::vector<GroundTruthNode> nodes_;
    std::vector<GroundTruthPhase> phases_;
    std::vector<Eigen::Quaterniond> segments_; ///< frame-major, kAllSegments order
    std::vector<Eigen::Vector3d> roots_;       ///< hip centre per frame, m
};

} // namespace inertialab
