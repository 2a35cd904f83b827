#include "scene/BodyAvatar.h"

#include "core/body/NodePlacement.h"

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCubeSource.h>
#include <vtkLineSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>

#include "scene/ActorPose.h"
#include <algorithm>
#include <utility>

namespace inertialab {
namespace {

using V = Eigen::Vector3d;

/// Node boxes, node frame (x along the segment, z out of the skin), m: a Shimmer-sized unit.
constexpr double kBoxX = 0.052;
constexpr double kBoxY = 0.034;
constexpr double kBoxZ = 0.016;

/// A capsule from a to b (segment frame, m): a tube with a cap on each end. A cap is the
/// sphere's outer half and a little more (to 100 degrees from its pole, so it meets the tube
/// without a crack): the inner half, hidden in the tube, was 40 % of the avatar's triangles,
/// which Mesa's software renderer paid for in every frame.
void addCapsule(vtkAppendPolyData* append, const V& a, const V& b, double radius)
{
    auto line = vtkSmartPointer<vtkLineSource>::New();
    line->SetPoint1(a.x(), a.y(), a.z());
    line->SetPoint2(b.x(), b.y(), b.z());
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputConnection(line->GetOutputPort());
    tube->SetRadius(radius);
    tube->SetNumberOfSides(18);
    tube->Update();
    append->AddInputData(tube->GetOutput());
    const V along = (b - a).norm() > 1e-9 ? V((b - a).normalized()) : V::UnitZ();
    for (const auto& [end, outward] : {std::pair{a, V(-along)}, std::pair{b, along}}) {
        auto cap = vtkSmartPointer<vtkSphereSource>::New(); // pole on +z
        cap->SetRadius(radius);
        cap->SetThetaResolution(18);
        cap->SetStartPhi(0.0);
        cap->SetEndPhi(100.0);
        cap->SetPhiResolution(6); // 20 degree steps, as the full spheres' 10 over 180
        // +z turned onto the outward axis, then moved to the end.
        const Eigen::AngleAxisd turn(Eigen::Quaterniond::FromTwoVectors(V::UnitZ(), outward));
        auto place = vtkSmartPointer<vtkTransform>::New();
        place->Translate(end.x(), end.y(), end.z());
        place->RotateWXYZ(turn.angle() * 180.0 / 3.14159265358979323846, turn.axis().x(),
                          turn.axis().y(), turn.axis().z());
        auto placed = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
        placed->SetInputConnection(cap->GetOutputPort());
        placed->SetTransform(place);
        placed->Update();
        append->AddInputData(placed->GetOutput());
    }
}

/// The limb's radius where its node sits (the model's skin depth), slightly slimmer so the
/// node boxes show on the surface.
double limbRadius(Segment s)
{
    for (BodyLocation l : kThesisBodyLocations) {
        if (NodePlacement::segmentOf(l) == s) {
            return 0.85 * NodePlacement::surfaceDepth(l);
        }
    }
    return 0.04;
}

vtkSmartPointer<vtkPolyData> segmentShape(const BodyModel& m, Segment s)
{
    auto append = vtkSmartPointer<vtkAppendPolyData>::New();
    const V& axis = m.axis(s);
    switch (s) {
    case Segment::Pelvis:
        addCapsule(append, m.jointInParent(Segment::RightThigh),
                   m.jointInParent(Segment::LeftThigh), 0.085);
        addCapsule(append, V(0, 0, 0.03), axis, 0.1);
        break;
    case Segment::Trunk:
        addCapsule(append, V(0, 0, 0.06), axis - V(0, 0, 0.06), 0.12);
        addCapsule(append, m.jointInParent(Segment::RightUpperArm),
                   m.jointInParent(Segment::LeftUpperArm), 0.055);
        break;
    case Segment::Head: {
        addCapsule(append, V::Zero(), 0.3 * axis, 0.045); // the neck
        auto skull = vtkSmartPointer<vtkSphereSource>::New();
        const V c = 0.6 * axis;
        skull->SetCenter(c.x(), c.y(), c.z());
        skull->SetRadius(0.1);
        skull->SetThetaResolution(32);
        skull->SetPhiResolution(24);
        skull->Update();
        append->AddInputData(skull->GetOutput());
        break;
    }
    case Segment::RightFoot:
    case Segment::LeftFoot: addCapsule(append, V::Zero(), axis, 0.035); break;
    case Segment::RightHand:
    case Segment::LeftHand: {
        // Palm and fingers, flattened across the palm (the y axis: the palms face the thighs).
        auto hand = vtkSmartPointer<vtkAppendPolyData>::New();
        addCapsule(hand, 0.2 * axis, 0.5 * axis, 0.036);
        addCapsule(hand, 0.5 * axis, 0.85 * axis, 0.03);
        auto flatten = vtkSmartPointer<vtkTransform>::New();
        flatten->Scale(1.0, 0.42, 1.0);
        auto flat = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
        flat->SetInputConnection(hand->GetOutputPort());
        flat->SetTransform(flatten);
        flat->Update();
        append->AddInputData(flat->GetOutput());
        break;
    }
    default: addCapsule(append, V::Zero(), axis, limbRadius(s)); break;
    }
    append->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(append->GetOutput());
    return out;
}

/// The joint sphere at a segment's proximal end, segment frame: a little wider than the end of
/// the capsule it joins (the parent's, the wider one), so it shows. None where the joint sits
/// inside the trunk or the pelvis (lower back, neck, hips).
vtkSmartPointer<vtkPolyData> jointShape(Segment s)
{
    double radius = 0.0;
    switch (s) {
    case Segment::RightUpperArm:
    case Segment::LeftUpperArm: radius = 1.1 * 0.055; break; // the shoulder bar
    case Segment::RightLowerArm: radius = 1.1 * limbRadius(Segment::RightUpperArm); break;
    case Segment::LeftLowerArm: radius = 1.1 * limbRadius(Segment::LeftUpperArm); break;
    case Segment::RightCalf: radius = 1.1 * limbRadius(Segment::RightThigh); break;
    case Segment::LeftCalf: radius = 1.1 * limbRadius(Segment::LeftThigh); break;
    case Segment::RightFoot: radius = 1.1 * limbRadius(Segment::RightCalf); break;
    case Segment::LeftFoot: radius = 1.1 * limbRadius(Segment::LeftCalf); break;
    case Segment::RightHand: radius = 1.1 * limbRadius(Segment::RightLowerArm); break;
    case Segment::LeftHand: radius = 1.1 * limbRadius(Segment::LeftLowerArm); break;
    default: return nullptr;
    }
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(18);
    sphere->SetPhiResolution(10);
    sphere->Update();
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->ShallowCopy(sphere->GetOutput());
    return out;
}

vtkSmartPointer<vtkActor> actorFor(vtkPolyData* shape)
{
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(shape);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
    actor->GetProperty()->SetSpecular(0.25);
    actor->GetProperty()->SetSpecularPower(20.0);
    return actor;
}

} // namespace

BodyAvatar::BodyAvatar(BodyModel model)
    : model_(std::move(model))
{
    tracked_.fill(true);
    for (Segment s : kAllSegments) {
        segments_[index(s)] = actorFor(segmentShape(model_, s));
        if (const auto joint = jointShape(s)) {
            joints_[index(s)] = actorFor(joint);
        }
    }
    applyColours();
    setPose(BodyPose{});
}

BodyAvatar::~BodyAvatar()
{
    for (vtkRenderer* r : std::vector<vtkRenderer*>(renderers_)) {
        removeFrom(r);
    }
}

void BodyAvatar::forEachActor(const std::function<void(vtkActor*)>& f) const
{
    for (const auto& a : segments_) {
        f(a);
    }
    for (const auto& a : joints_) {
        if (a) {
            f(a);
        }
    }
    for (const auto& a : nodeActors_) {
        f(a);
    }
}

void BodyAvatar::addTo(vtkRenderer* renderer)
{
    if (std::find(renderers_.begin(), renderers_.end(), renderer) != renderers_.end()) {
        return;
    }
    renderers_.push_back(renderer);
    forEachActor([renderer](vtkActor* a) { renderer->AddActor(a); });
}

void BodyAvatar::removeFrom(vtkRenderer* renderer)
{
    const auto it = std::find(renderers_.begin(), renderers_.end(), renderer);
    if (it == renderers_.end()) {
        return;
    }
    renderers_.erase(it);
    forEachActor([renderer](vtkActor* a) { renderer->RemoveActor(a); });
}

void BodyAvatar::setVisible(bool visible)
{
    visible_ = visible;
    forEachActor([visible](vtkActor* a) { a->SetVisibility(visible ? 1 : 0); });
}

void BodyAvatar::setTracked(const std::array<bool, kSegmentCount>& tracked)
{
    tracked_ = tracked;
    applyColours();
}

void BodyAvatar::setNodes(const std::vector<NodeBox>& nodes)
{
    for (vtkRenderer* r : renderers_) {
        for (const auto& a : nodeActors_) {
            r->RemoveActor(a);
        }
    }
    nodes_ = nodes;
    nodeActors_.clear();
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        auto box = vtkSmartPointer<vtkCubeSource>::New();
        box->SetXLength(kBoxX);
        box->SetYLength(kBoxY);
        box->SetZLength(kBoxZ);
        box->Update();
        auto shape = vtkSmartPointer<vtkPolyData>::New();
        shape->ShallowCopy(box->GetOutput());
        nodeActors_.push_back(actorFor(shape));
        nodeActors_.back()->SetVisibility(visible_ ? 1 : 0);
        for (vtkRenderer* r : renderers_) {
            r->AddActor(nodeActors_.back());
        }
    }
    applyColours();
    setPose(pose_);
}

std::vector<BodyAvatar::NodeBox> BodyAvatar::boxesFor(const std::vector<BodyLocation>& locations,
                                                      const BodyModel& model,
                                                      const std::vector<Eigen::Quaterniond>& mounts)
{
    std::vector<NodeBox> boxes;
    for (std::size_t i = 0; i < locations.size() && i < mounts.size(); ++i) {
        boxes.push_back({NodePlacement::segmentOf(locations[i]),
                         NodePlacement::mountPoint(locations[i], model), mounts[i],
                         nodeRgb(static_cast<int>(i))});
    }
    return boxes;
}

void BodyAvatar::setGhost(const Rgb& color, double opacity)
{
    ghost_ = color;
    ghostOpacity_ = opacity;
    applyColours();
}

void BodyAvatar::applyColours()
{
    auto set = [](vtkActor* a, const Rgb& c, double opacity) {
        a->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
        a->GetProperty()->SetOpacity(opacity);
    };
    for (Segment s : kAllSegments) {
        vtkActor* a = segments_[index(s)];
        if (ghost_) {
            set(a, *ghost_, ghostOpacity_);
        } else if (tracked_[index(s)]) {
            set(a, Rgb{222, 206, 186}, 1.0);
        } else {
            set(a, Rgb{140, 150, 166}, 1.0); // untracked: follows its parent
        }
    }
    for (const auto& a : joints_) {
        if (a) {
            set(a, ghost_.value_or(Rgb{120, 104, 92}), ghost_ ? ghostOpacity_ : 1.0);
        }
    }
    for (std::size_t i = 0; i < nodeActors_.size(); ++i) {
        set(nodeActors_[i], ghost_.value_or(nodes_[i].color), ghost_ ? ghostOpacity_ : 1.0);
    }
}

void BodyAvatar::setPose(const BodyPose& pose)
{
    pose_ = pose;
    const auto joints = model_.jointPositions(pose);
    for (Segment s : kAllSegments) {
        setActorPose(segments_[index(s)], pose[s], joints[index(s)]);
        if (joints_[index(s)]) {
            setActorPose(joints_[index(s)], pose[s], joints[index(s)]);
        }
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
        const NodeBox& n = nodes_[i];
        setActorPose(nodeActors_[i], pose[n.segment] * n.mount,
                     joints[index(n.segment)] + pose[n.segment] * n.position);
    }
}

Eigen::Vector3d BodyAvatar::segmentOrigin(Segment s) const
{
    vtkMatrix4x4* m = segments_[index(s)]->GetUserMatrix();
    return {m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3)};
}

std::optional<Eigen::Vector3d> BodyAvatar::jointSphere(Segment s) const
{
    if (!joints_[index(s)]) {
        return std::nullopt;
    }
    vtkMatrix4x4* m = joints_[index(s)]->GetUserMatrix();
    return Eigen::Vector3d(m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3));
}

Eigen::Vector3d BodyAvatar::nodePosition(std::size_t node) const
{
    vtkMatrix4x4* m = nodeActors_.at(node)->GetUserMatrix();
    return {m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3)};
}

} // namespace inertialab
