#include "core/analysis/TruthAlignedSession.h"

#include "core/Error.h"
#include "core/pipeline/ProcessedSession.h"

#include <cmath>

namespace inertialab {

TruthAlignedSession TruthAlignedSession::open(const std::filesystem::path& sessionFolder)
{
    return of(ProcessedSession::open(sessionFolder));
}

TruthAlignedSession TruthAlignedSession::of(const ProcessedSession& processed)
{
    const Session& session = processed.session;
    if (!GroundTruth::existsIn(session.folder())) {
        throw FormatError("the session has no ground_truth/truth.json, so there is nothing to "
                          "score the orientations against (simulated sessions have one).",
                          session.folder());
    }
    TruthAlignedSession a;
    a.folder = session.folder();
    a.manifest = session.manifest();
    a.truth = GroundTruth::load(session.folder());
    const std::filesystem::path truthFile = a.folder / "ground_truth" / "truth.json";
    const double rate = a.manifest.samplingRateHz;
    if (std::abs(a.truth.rateHz() - rate) > 1e-9) {
        throw FormatError("the truth has " + std::to_string(a.truth.rateHz()) +
                              " frames per second but the session samples at " +
                              std::to_string(rate) + " Hz.",
                          truthFile);
    }
    a.synced = processed.requireSynced();
    const double truthEndS = static_cast<double>(a.truth.frames() - 1) / a.truth.rateHz();
    for (std::size_t i = 0; i < a.synced.nodes.size(); ++i) {
        const SynchronizedNode& s = a.synced.nodes[i];
        const NodeSyncReport& r = a.synced.report.nodes[i];
        const GroundTruthNode* t = a.truth.node(s.id);
        if (t == nullptr) {
            throw FormatError("node " + std::to_string(s.id) + " is not in the ground truth.",
                              truthFile);
        }
        if (t->clockPpm != 0.0 || r.resampled) {
            throw FormatError("node " + std::to_string(s.id) + "'s clock runs off (" +
                                  std::to_string(t->clockPpm) +
                                  " ppm); scoring against the truth needs exact clocks "
                                  "(simulate without --clock-ppm).",
                              truthFile);
        }
        // Synchronized sample j is the node's own sample k = j + (common begin - its delay),
        // taken at start_time_s + k / rate of session time, between two truth frames.
        if (s.stream.size() == 0) {
            throw FormatError("node " + std::to_string(s.id) +
                                  " has no samples in the range every node covers.",
                              a.folder);
        }
        const std::int64_t firstOwn = a.synced.report.commonBeginSample - r.delaySamples;
        const double first = t->startTimeS + static_cast<double>(firstOwn) / rate;
        const double last = first + static_cast<double>(s.stream.size() - 1) / rate;
        if (firstOwn < 0 || last > truthEndS + 1.0 / rate) {
            throw FormatError("node " + std::to_string(s.id) + "'s samples run to " +
                                  std::to_string(last) + " s but the truth ends at " +
                                  std::to_string(truthEndS) +
                                  " s; the truth does not belong to these recordings.",
                              a.folder / "ground_truth" / "segments.csv");
        }
        a.firstSampleS.push_back(first);
        a.truthNodes.push_back(t);
    }
    return a;
}

BodyPose TruthAlignedSession::truthPoseAt(std::size_t frame) const
{
    BodyPose pose;
    const double t = timeOf(0, frame);
    for (Segment s : kAllSegments) {
        pose[s] = truth.segmentAt(s, t);
    }
    return pose;
}

} // namespace inertialab
