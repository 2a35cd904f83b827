#pragma once

#include <Eigen/Geometry>

class vtkActor;

namespace inertialab {

/// Puts an actor whose geometry is built in its segment's frame at the segment's orientation
/// and origin (metres), through the actor's user matrix; the IMU avatar and the lab mannequin
/// both move this way.
void setActorPose(vtkActor* actor, const Eigen::Quaterniond& orientation,
                  const Eigen::Vector3d& origin);

} // namespace inertialab
