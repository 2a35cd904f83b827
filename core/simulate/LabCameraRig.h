#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace inertialab {

/// Where a synthetic lab camera stands and looks (earth frame: x forward at the start, y left,
/// z up; m), and its vertical field of view.
struct LabCamera {
    std::string view; ///< "front" or "side"
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d focalPoint = Eigen::Vector3d::Zero();
    double viewAngleDeg = 45.0;
};

/// The lab's two fixed cameras for a recording: one ahead of the subject (who starts facing +x)
/// and one on their right, both at 1.3 m and far enough back that the whole area the hip centre
/// covers, plus a body's reach around it, stays in a 16:9 picture.
class LabCameraRig {
public:
    /// `hipMin`, `hipMax`: the hip centre's extent over the recording, m.
    static std::vector<LabCamera> frontAndSide(const Eigen::Vector3d& hipMin,
                                               const Eigen::Vector3d& hipMax,
                                               double aspect = 16.0 / 9.0);
};

} // namespace inertialab
