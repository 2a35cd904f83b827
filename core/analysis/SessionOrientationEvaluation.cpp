#include "core/analysis/SessionOrientationEvaluation.h"

#include "core/Error.h"
#include "core/analysis/OrientationError.h"
#include "core/io/GroundTruth.h"
#include "core/orientation/SessionOrientation.h"
#include "core/session/Session.h"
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
        if (first < 0) {
            throw FormatError("node " + std::to_string(s.id) +
                                  " starts before the ground truth's first frame; the truth "
                                  "does not belong to these recordings.",
                              session.folder() / "ground_truth" / "truth.json");
        }
        const std::size_t count = std::min<std::size_t>(
            s.stream.size(), static_cast<std::size_t>(std::max<std::int64_t>(
                                 0, static_cast<std::int64_t>(truth.frames()) - first)));
        for (std::size_t j = 0; j < count; ++j) {
            n.gyr.push_back(s.stream.gyr[j]);
            n.acc.push_back(s.stream.acc[j]);
            n.truth.push_back(truth.nodeOrientation(*t, static_cast<std::size_t>(first) + j));
        }
        p.nodes.push_back(std::move(n));
    }
    return p;
}

std::vector<NodeOrientationScore>
SessionOrientationEvaluation::score(const Prepared& data, const std::string& estimatorId)
{
    std::vector<NodeSignals> signals;
    for (const Node& n : data.nodes) {
        signals.push_back({n.id, &n.gyr, &n.acc});
    }
    const auto tracks = SessionOrientation::run(signals, estimatorId, data.rateHz);
    std::vector<NodeOrientationScore> out;
    for (std::size_t k = 0; k < data.nodes.size(); ++k) {
        const Node& n = data.nodes[k];
        const std::vector<Eigen::Quaterniond>& q = tracks[k];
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
