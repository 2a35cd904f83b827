#include "core/analysis/SessionOrientationEvaluation.h"

#include "core/Error.h"
#include "core/analysis/OrientationError.h"
#include "core/io/GroundTruth.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/orientation/InitialAttitude.h"
#include "core/session/Session.h"
#include "core/sync/MotionOnsetDetector.h"
#include "core/sync/SessionSynchronizer.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

SessionOrientationEvaluation::Prepared
SessionOrientationEvaluation::prepare(const std::filesystem::path& sessionFolder)
{
    const Session session = Session::open(sessionFolder);
    if (!GroundTruth::existsIn(session.folder())) {
        throw FormatError("the session has no ground_truth/truth.json, so there is nothing to "
                          "score the orientations against (simulated sessions have one).",
                          session.folder());
    }
    const GroundTruth truth = GroundTruth::load(session.folder());
    Prepared p;
    p.rateHz = session.manifest().samplingRateHz;
    const SynchronizedSession synced =
        SessionSynchronizer({}, p.rateHz).run(SessionSynchronizer::inputsOf(session));
    for (std::size_t i = 0; i < synced.nodes.size(); ++i) {
        const SynchronizedNode& s = synced.nodes[i];
        const NodeSyncReport& r = synced.report.nodes[i];
        const GroundTruthNode* t = truth.node(s.id);
        if (t == nullptr) {
            throw FormatError("node " + std::to_string(s.id) + " is not in the ground truth.",
                              session.folder() / "ground_truth" / "truth.json");
        }
        Node n;
        n.id = s.id;
        n.location = r.location;
        // Synchronized sample j is the node's own sample j + (common begin - its delay); its
        // own sample k was taken at start_time_s + k / rate, which is a truth frame.
        const std::int64_t first = std::llround(t->startTimeS * truth.rateHz()) +
                                   synced.report.commonBeginSample - r.delaySamples;
        const std::size_t count = std::min<std::size_t>(
            s.stream.size(), static_cast<std::size_t>(std::max<std::int64_t>(
                                 0, static_cast<std::int64_t>(truth.frames()) - first)));
        for (std::size_t j = 0; j < count; ++j) {
            n.gyr.push_back(s.stream.gyr[j]);
            n.acc.push_back(s.stream.acc[j]);
            n.truth.push_back(truth.nodeOrientation(*t, static_cast<std::size_t>(first) + j));
        }
        // The still lead-in: gravity over the rest before the first motion.
        CalibratedStream head;
        head.gyr = n.gyr;
        head.acc = n.acc;
        head.time.assign(n.gyr.size(), 0);
        const auto onset = MotionOnsetDetector().find(head);
        n.initial =
            InitialAttitude::fromStillWindow(n.acc, 0, onset ? onset->sample : n.acc.size());
        p.nodes.push_back(std::move(n));
    }
    return p;
}

std::vector<NodeOrientationScore>
SessionOrientationEvaluation::score(const Prepared& data, const std::string& estimatorId)
{
    std::vector<NodeOrientationScore> out;
    for (const Node& n : data.nodes) {
        const auto estimator = EstimatorRegistry::create(estimatorId, 1.0 / data.rateHz);
        const std::vector<Eigen::Quaterniond> q = estimator->track(n.gyr, n.acc, n.initial);
        NodeOrientationScore s;
        s.id = n.id;
        s.location = n.location;
        double sum = 0.0;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const double e = OrientationError::between(q[i], n.truth[i]).inclinationDeg;
            sum += e * e;
            s.inclinationMaxDeg = std::max(s.inclinationMaxDeg, e);
        }
        s.samples = q.size();
        s.inclinationRmseDeg = q.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(q.size()));
        out.push_back(s);
    }
    return out;
}

} // namespace inertialab
