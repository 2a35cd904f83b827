#include "core/analysis/SessionOrientationEvaluation.h"

#include "core/Error.h"
#include "core/analysis/OrientationError.h"
#include "core/io/GroundTruth.h"
#include "core/orientation/SessionOrientation.h"
#include "core/session/Session.h"
#include "core/sync/SessionSynchronizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
    if (std::abs(truth.rateHz() - p.rateHz) > 1e-9) {
        throw FormatError("the truth has " + std::to_string(truth.rateHz()) +
                              " frames per second but the session samples at " +
                              std::to_string(p.rateHz) + " Hz.",
                          session.folder() / "ground_truth" / "truth.json");
    }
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
        const std::filesystem::path truthFile = session.folder() / "ground_truth" / "truth.json";
        if (t->clockPpm != 0.0 || r.resampled) {
            throw FormatError("node " + std::to_string(s.id) + "'s clock runs off (" +
                                  std::to_string(t->clockPpm) +
                                  " ppm); scoring against the truth needs exact clocks "
                                  "(simulate without --clock-ppm).",
                              truthFile);
        }
        Node n;
        n.id = s.id;
        n.location = r.location;
        // Synchronized sample j is the node's own sample k = j + (common begin - its delay),
        // taken at start_time_s + k / rate of session time, between two truth frames.
        const std::int64_t firstOwn = synced.report.commonBeginSample - r.delaySamples;
        const double lastS =
            t->startTimeS +
            static_cast<double>(firstOwn + static_cast<std::int64_t>(s.stream.size()) - 1) /
                p.rateHz;
        const double truthEndS = static_cast<double>(truth.frames() - 1) / truth.rateHz();
        if (firstOwn < 0 || lastS > truthEndS + 1.0 / truth.rateHz()) {
            throw FormatError("node " + std::to_string(s.id) + "'s samples run to " +
                                  std::to_string(lastS) + " s but the truth ends at " +
                                  std::to_string(truthEndS) +
                                  " s; the truth does not belong to these recordings.",
                              session.folder() / "ground_truth" / "segments.csv");
        }
        n.gyr = s.stream.gyr;
        n.acc = s.stream.acc;
        n.truth.reserve(n.gyr.size());
        for (std::size_t j = 0; j < n.gyr.size(); ++j) {
            const double timeS =
                t->startTimeS +
                static_cast<double>(firstOwn + static_cast<std::int64_t>(j)) / p.rateHz;
            n.truth.push_back(truth.nodeOrientationAt(*t, timeS));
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
        s.inclinationRmseDeg = q.empty() ? std::numeric_limits<double>::quiet_NaN()
                                         : std::sqrt(sum / static_cast<double>(q.size()));
        out.push_back(s);
    }
    return out;
}

} // namespace inertialab
