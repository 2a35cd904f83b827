#pragma once

#include "core/Error.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace inertialab {

/// One node's synchronized, zero-error compensated signals, as the orientation step reads them.
struct NodeSignals {
    int id = 0;
    const std::vector<Eigen::Vector3d>* gyr = nullptr; ///< rad/s
    const std::vector<Eigen::Vector3d>* acc = nullptr; ///< m/s^2
};

/// The orientation step for a whole session: every node through one estimator, nodes in
/// parallel, each from the gravity of its rest before the first motion (heading 0).
class SessionOrientation {
public:
    struct Options {
        unsigned threads = 0; ///< 0: one per hardware thread
        /// Called after each node, from the worker that finished it (serialised); what it
        /// throws ends the run and is rethrown.
        std::function<void(std::size_t done, std::size_t all)> progress;
        /// Checked before each node; when set, run() stops early and throws Cancelled.
        const std::atomic<bool>* cancel = nullptr;
        /// Where each node's track starts (node to earth), in the nodes' order; empty: from
        /// initialOf() its signals.
        std::vector<Eigen::Quaterniond> initial;
    };

    /// Thrown when Options::cancel was set.
    class Cancelled : public Error {
    public:
        Cancelled()
            : Error("the orientation estimation was cancelled.")
        {
        }
    };

    /// Gravity over the samples before eq 6.1's first motion start, searched in the first two
    /// minutes (all of them when it starts later or never; the first 0.5 s if it moves at
    /// once), heading 0.
    static Eigen::Quaterniond initialOf(const std::vector<Eigen::Vector3d>& gyr,
                                        const std::vector<Eigen::Vector3d>& acc, double rateHz);
    /// The samples initialOf() averages: [0, this).
    static std::size_t stillSamples(const std::vector<Eigen::Vector3d>& gyr, double rateHz);

    /// Node to earth per sample, per node in the input order. Rethrows the first estimator
    /// error (FormatError naming the sample for NaN input, with the node's id in the sentence)
    /// after every worker has stopped. Throws Error for an unknown estimator id and for a node
    /// whose gyroscope and accelerometer differ in length.
    static std::vector<std::vector<Eigen::Quaterniond>> run(const std::vector<NodeSignals>& nodes,
                                                            const std::string& estimatorId,
                                                            double rateHz, const Options& options);
    static std::vector<std::vector<Eigen::Quaterniond>>
    run(const std::vector<NodeSignals>& nodes, const std::string& estimatorId, double rateHz)
    {
        return run(nodes, estimatorId, rateHz, Options{});
    }
};

} // namespace inertialab
