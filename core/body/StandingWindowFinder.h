#pragma once

#include "core/body/BodyModel.h"
#include "core/io/BodyLocation.h"

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace inertialab {

struct StandingWindowParams {
    double minS = 1.0;         ///< still for at least this long, s
    double maxRateDegS = 8.0;  ///< every node's |w| below this at every sample (eq 6.1's H1)
    double maxAccDevMs2 = 0.5; ///< and its |a| within this of 9.81 m/s^2
    double maxTiltDeg = 30.0;  ///< gravity within this of where the nominal strap puts it
};

/// Finds, for each node, where its segment stands upright and the whole body is still
/// (docs/body.md): the calibration pose its mount comes from. A session may start lying
/// (ADL 1) or sitting (ADL 3), so the first still window is not necessarily it; a segment is
/// upright when its node sees gravity roughly where its nominal strap on an upright segment
/// would (the straps' own tilts stay under 13 deg, the back node's under 24; 30 is allowed).
/// Sitting upright calibrates the trunk, the pelvis and hanging arms, but not the thighs.
class StandingWindowFinder {
public:
    struct Window {
        std::size_t begin = 0;
        std::size_t end = 0; ///< exclusive
    };
    struct Node {
        BodyLocation location = BodyLocation::Waist;
        const std::vector<Eigen::Vector3d>* gyr = nullptr; ///< rad/s
        const std::vector<Eigen::Vector3d>* acc = nullptr; ///< m/s^2
    };
    /// Per node, the first still stretch (as long as it lasts) in which its segment is upright;
    /// nothing for a node whose segment never is. Throws Error when the tracks differ in length.
    static std::vector<std::optional<Window>> find(const std::vector<Node>& nodes,
                                                   const BodyModel& model, double rateHz,
                                                   const StandingWindowParams& params = {});
};

} // namespace inertialab
