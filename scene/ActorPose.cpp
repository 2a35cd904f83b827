#include "scene/ActorPose.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>

namespace inertialab {

void setActorPose(vtkActor* actor, const Eigen::Quaterniond& orientation,
                  const Eigen::Vector3d& origin)
{
    vtkMatrix4x4* m = actor->GetUserMatrix();
    if (m == nullptr) {
        auto fresh = vtkSmartPointer<vtkMatrix4x4>::New();
        actor->SetUserMatrix(fresh);
        m = fresh;
    }
    const Eigen::Matrix3d r = orientation.toRotationMatrix();
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            m->SetElement(i, j, r(i, j));
        }
        m->SetElement(i, 3, origin[i]);
    }
    m->Modified();
    actor->Modified();
}

} // namespace inertialab
