#include "core/analysis/SessionOrientationEvaluation.h"

#include "core/analysis/OrientationError.h"
#include "core/analysis/TruthAlignedSession.h"
#include "core/orientation/SessionOrientation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inertialab {

SessionOrientationEvaluation::Prepared
SessionOrientationEvaluation::prepare(const std::filesystem::path& sessionFolder)
{
    return prepare(ProcessedSession::open(sessionFolder));
}

SessionOrientationEvaluation::Prepared
SessionOrientationEvaluation::prepare(const ProcessedSession& processed)
{
    const TruthAlignedSession a = TruthAlignedSession::of(processed);
    Prepared p;
    p.rateHz = a.rateHz();
    for (std::size_t i = 0; i < a.synced.nodes.size(); ++i) {
        const SynchronizedNode& s = a.synced.nodes[i];
        Node n;
        n.id = s.id;
        n.location = a.synced.report.nodes[i].location;
        n.gyr = s.stream.gyr;
        n.acc = s.stream.acc;
        n.truth.reserve(n.gyr.size());
        for (std::size_t j = 0; j < n.gyr.size(); ++j) {
            n.truth.push_back(a.truth.nodeOrientationAt(*a.truthNodes[i], a.timeOf(i, j)));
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
        out.push_back(scoreTrack(n.id, n.location, tracks[k], n.truth));
    }
    return out;
}

NodeOrientationScore
SessionOrientationEvaluation::scoreTrack(int id, BodyLocation location,
                                         const std::vector<Eigen::Quaterniond>& track,
                                         const std::vector<Eigen::Quaterniond>& reference)
{
    NodeOrientationScore s;
    s.id = id;
    s.location = location;
    const std::size_t n = std::min(track.size(), reference.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double e = OrientationError::between(track[i], reference[i]).inclinationDeg;
        sum += e * e;
        s.inclinationMaxDeg = std::max(s.inclinationMaxDeg, e);
    }
    s.samples = n;
    s.inclinationRmseDeg =
        n == 0 ? std::numeric_limits<double>::quiet_NaN() : std::sqrt(sum / static_cast<double>(n));
    return s;
}

} // namespace inertialab
