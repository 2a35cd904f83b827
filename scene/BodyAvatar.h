#pragma once

#include "core/body/BodyModel.h"
#include "core/body/BodyPose.h"
#include "core/io/BodyLocation.h"

#include <vtkSmartPointer.h>

#include "scene/Rgb.h"
#include <array>
#include <functional>
#include <optional>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace inertialab {

/// The IMU avatar in a VTK scene: each segment a shaded capsule proportional to the subject,
/// each joint a darker sphere a little wider than the limb, the nodes as small boxes at their
/// straps in their
/// plot colours. Segments without a node of their own are drawn grey-blue ("untracked": they
/// follow their parent). A ghost avatar (a second estimator, or the truth) is the same class drawn
/// in one translucent colour.
class BodyAvatar {
public:
    struct NodeBox {
        Segment segment = Segment::Pelvis;
        Eigen::Vector3d position = Eigen::Vector3d::Zero();        ///< segment frame, m
        Eigen::Quaterniond mount = Eigen::Quaterniond::Identity(); ///< node to segment
        Rgb color;
    };

    /// The node boxes of a session's nodes (in its order, coloured by nodeRgb) on their
    /// segments, with the mounts the body step found.
    static std::vector<NodeBox> boxesFor(const std::vector<BodyLocation>& locations,
                                         const BodyModel& model,
                                         const std::vector<Eigen::Quaterniond>& mounts);

    explicit BodyAvatar(BodyModel model);
    ~BodyAvatar();
    BodyAvatar(const BodyAvatar&) = delete;
    BodyAvatar& operator=(const BodyAvatar&) = delete;

    void addTo(vtkRenderer* renderer);
    void removeFrom(vtkRenderer* renderer);
    void setVisible(bool visible);
    bool isVisible() const { return visible_; }

    /// Which segments a node drives; the others are drawn as untracked.
    void setTracked(const std::array<bool, kSegmentCount>& tracked);
    void setNodes(const std::vector<NodeBox>& nodes);
    /// Draws every part in one colour and opacity (the ghost).
    void setGhost(const Rgb& color, double opacity);
    /// Places every part: segment orientations and the hip centre from `pose`.
    void setPose(const BodyPose& pose);

    /// Where the avatar's segment frame is now (proximal joint, earth frame, m): what tests
    /// compare with the PoseTrack.
    Eigen::Vector3d segmentOrigin(Segment s) const;
    /// Where the joint sphere at the segment's proximal joint is drawn, if it has one.
    std::optional<Eigen::Vector3d> jointSphere(Segment s) const;
    Eigen::Vector3d nodePosition(std::size_t node) const;
    std::size_t nodeCount() const { return nodes_.size(); }
    bool tracked(Segment s) const { return tracked_[index(s)]; }

private:
    void applyColours();
    /// Segments, joints and node boxes: every actor the avatar puts in a scene.
    void forEachActor(const std::function<void(vtkActor*)>& f) const;

    BodyModel model_;
    std::array<vtkSmartPointer<vtkActor>, kSegmentCount> segments_;
    /// The sphere at a segment's proximal joint (shoulders, elbows, knees, ankles).
    std::array<vtkSmartPointer<vtkActor>, kSegmentCount> joints_;
    std::vector<vtkSmartPointer<vtkActor>> nodeActors_;
    std::vector<NodeBox> nodes_;
    std::vector<vtkRenderer*> renderers_;
    std::array<bool, kSegmentCount> tracked_{};
    std::optional<Rgb> ghost_; ///< set: drawn as the translucent ghost
    double ghostOpacity_ = 0.35;
    bool visible_ = true;
    BodyPose pose_;
};

} // namespace inertialab
