#include "scene/LabMannequin.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include "scene/ActorPose.h"
#include <Eigen/Geometry>

namespace inertialab {
namespace {

using V = Eigen::Vector3d;

constexpr double kWood[3] = {0.86, 0.70, 0.50};
constexpr double kJointWood[3] = {0.56, 0.39, 0.25};

/// An ellipsoid with semi-axes `radii` (x, y, z of its own frame), its z turned onto `along`,
/// centred at `centre` (segment frame, m).
vtkSmartPointer<vtkActor> ellipsoid(const V& centre, const V& along, const V& radii,
                                    const double colour[3])
{
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(V::UnitZ(), along);
    const Eigen::AngleAxisd aa(turn);
    auto place = vtkSmartPointer<vtkTransform>::New();
    place->Translate(centre.x(), centre.y(), centre.z());
    place->RotateWXYZ(aa.angle() * 180.0 / M_PI, aa.axis().x(), aa.axis().y(), aa.axis().z());
    place->Scale(radii.x(), radii.y(), radii.z());
    auto shaped = vtkSmartPointer<vtkTransformPolyDataFilter>::New();
    shaped->SetInputConnection(sphere->GetOutputPort());
    shaped->SetTransform(place);
    shaped->Update();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(shaped->GetOutput());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->SetUserMatrix(vtkSmartPointer<vtkMatrix4x4>::New());
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetSpecular(0.35);
    actor->GetProperty()->SetSpecularPower(30.0);
    return actor;
}

/// Half-thickness of a limb's ellipsoid, m.
double limbRadius(Segment s)
{
    switch (s) {
    case Segment::RightUpperArm:
    case Segment::LeftUpperArm: return 0.048;
    case Segment::RightLowerArm:
    case Segment::LeftLowerArm: return 0.038;
    case Segment::RightThigh:
    case Segment::LeftThigh: return 0.075;
    case Segment::RightCalf:
    case Segment::LeftCalf: return 0.055;
    default: return 0.05;
    }
}

} // namespace

LabMannequin::LabMannequin(BodyModel model)
    : model_(std::move(model))
{
    for (Segment s : kAllSegments) {
        const V axis = model_.axis(s);
        const double length = axis.norm();
        V centre = 0.5 * axis;
        V radii(limbRadius(s), limbRadius(s), 0.5 * length);
        V along = axis.normalized();
        switch (s) {
        case Segment::Pelvis:
            centre = 0.5 * (model_.jointInParent(Segment::RightThigh) +
                            model_.jointInParent(Segment::LeftThigh)) +
                     V(0, 0, 0.02);
            radii = V(0.10, 0.17, 0.11);
            break;
        case Segment::Trunk: radii = V(0.11, 0.17, 0.5 * length); break;
        case Segment::Head:
            centre = 0.55 * axis;
            radii = V(0.095, 0.08, 0.12);
            break;
        case Segment::RightFoot:
        case Segment::LeftFoot: radii = V(0.04, 0.035, 0.5 * length); break;
        case Segment::RightHand:
        case Segment::LeftHand: // a mitten, flat across the palm
            centre = 0.45 * axis;
            radii = V(0.04, 0.016, 0.45 * length);
            along = V::UnitZ(); // the same ellipsoid as -z, without a turn that moves its y
            break;
        default: break;
        }
        segments_[index(s)] = ellipsoid(centre, along, radii, kWood);
        const bool ballJoint = s != Segment::Pelvis && s != Segment::Trunk && s != Segment::Head;
        if (ballJoint) {
            const bool hand = s == Segment::RightHand || s == Segment::LeftHand;
            const double r = s == Segment::RightFoot || s == Segment::LeftFoot
                                 ? 0.045
                                 : (hand ? 0.03 : 0.8 * limbRadius(s) + 0.012);
            joints_.emplace_back(s, ellipsoid(V::Zero(), V::UnitZ(), V(r, r, r), kJointWood));
        }
    }
}

LabMannequin::~LabMannequin() = default;

void LabMannequin::addTo(vtkRenderer* renderer) const
{
    for (const auto& a : segments_) {
        renderer->AddActor(a);
    }
    for (const auto& [s, a] : joints_) {
        renderer->AddActor(a);
    }
}

void LabMannequin::setPose(const BodyPose& pose)
{
    const auto origins = model_.jointPositions(pose);
    for (Segment s : kAllSegments) {
        setActorPose(segments_[index(s)], pose[s], origins[index(s)]);
    }
    for (const auto& [s, a] : joints_) {
        setActorPose(a, pose[s], origins[index(s)]);
    }
}

} // namespace inertialab
