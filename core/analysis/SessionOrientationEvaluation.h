#pragma once

#include "core/io/BodyLocation.h"
#include "core/pipeline/ProcessedSession.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

/// One estimator on one node of a session with ground truth.
struct NodeOrientationScore {
    int id = 0;
    BodyLocation location = BodyLocation::Waist;
    double inclinationRmseDeg = 0.0; ///< BROAD's inclination error, RMS over every sample
    double inclinationMaxDeg = 0.0;
    std::size_t samples = 0;
};

/// Runs estimators on a simulated session the way the workbench does (calibration files,
/// synchronization with zero-error compensation, SessionOrientation) and scores each node
/// against the simulator's truth (docs/algorithms.md).
class SessionOrientationEvaluation {
public:
    struct Node {
        int id = 0;
        BodyLocation location = BodyLocation::Waist;
        std::vector<Eigen::Vector3d> gyr;      ///< rad/s, synchronized, zero error removed
        std::vector<Eigen::Vector3d> acc;      ///< m/s^2
        std::vector<Eigen::Quaterniond> truth; ///< node to earth, per sample
    };
    struct Prepared {
        double rateHz = 50.0;
        std::vector<Node> nodes;
    };
    /// Throws the loaders' errors, SyncError, or FormatError when the session has no
    /// ground_truth/ or a node is missing from it.
    static Prepared prepare(const std::filesystem::path& sessionFolder);
    /// The same for a session already processed (the workbench's): only the truth is read.
    static Prepared prepare(const ProcessedSession& processed);
    /// Per node, in the session's order. Throws Error for an unknown estimator id.
    static std::vector<NodeOrientationScore> score(const Prepared& data,
                                                   const std::string& estimatorId);
    /// One node's track (node to earth per sample) against a reference (the truth, or another
    /// estimator's track): BROAD's inclination error over the samples both have.
    static NodeOrientationScore scoreTrack(int id, BodyLocation location,
                                           const std::vector<Eigen::Quaterniond>& track,
                                           const std::vector<Eigen::Quaterniond>& reference);
};

} // namespace inertialab
