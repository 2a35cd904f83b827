#pragma once

#include "core/body/BodyModel.h"
#include "core/body/BodyPose.h"
#include "core/simulate/LabCameraRig.h"
#include "core/video/VideoFrame.h"

#include <memory>
#include <string>

namespace inertialab {

/// Renders what a lab camera sees, off screen with VTK (no Qt): a simple room (tiled floor, two
/// walls) and the subject as a wooden mannequin, with a caption in the bottom-left corner. The
/// VTK build here draws through X, so it needs a display (xvfb-run provides one).
class LabSceneRenderer {
public:
    /// `walls`: the room's extent the walls stand at (earth frame, m): behind the subject as
    /// the front camera sees them, and opposite the side camera.
    LabSceneRenderer(const BodyModel& model, int width, int height);
    ~LabSceneRenderer();
    LabSceneRenderer(const LabSceneRenderer&) = delete;
    LabSceneRenderer& operator=(const LabSceneRenderer&) = delete;

    /// Builds the room for a recording whose hip centre stays within [hipMin, hipMax].
    void setRoom(const Eigen::Vector3d& hipMin, const Eigen::Vector3d& hipMax);
    void setCamera(const LabCamera& camera);
    VideoFrame render(const BodyPose& pose, const std::string& caption);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace inertialab
