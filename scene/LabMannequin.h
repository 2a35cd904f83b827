#pragma once

#include "core/body/BodyModel.h"
#include "core/body/BodyPose.h"

#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace inertialab {

/// The subject as the lab cameras film it: a wooden artist's mannequin of ellipsoids with ball
/// joints, proportioned by the subject's segment lengths. Deliberately unlike the IMU avatar
/// (capsules, node boxes, plot colours), so that nobody mistakes the video for the estimate.
/// VTK only, no Qt: the command line renders with it.
class LabMannequin {
public:
    explicit LabMannequin(BodyModel model);
    ~LabMannequin();
    LabMannequin(const LabMannequin&) = delete;
    LabMannequin& operator=(const LabMannequin&) = delete;

    void addTo(vtkRenderer* renderer) const;
    void setPose(const BodyPose& pose);

private:
    BodyModel model_;
    std::array<vtkSmartPointer<vtkActor>, kSegmentCount> segments_;
    std::vector<std::pair<Segment, vtkSmartPointer<vtkActor>>> joints_; ///< at proximal ends
};

} // namespace inertialab
