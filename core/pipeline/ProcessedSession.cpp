#include "core/pipeline/ProcessedSession.h"

#include "core/Error.h"
#include "core/calibration/StreamCalibrator.h"
#include "core/pipeline/Digest.h"
#include "core/pipeline/ProcessingVersion.h"
#include "core/session/ProcessingFolder.h"

#include <algorithm>
#include <cstdio>

namespace inertialab {
namespace {

std::string digestOf(const SynchronizedSession& s)
{
    Digest d;
    d.addValue(s.report.rateHz);
    d.addValue(s.nodes.size());
    for (const SynchronizedNode& n : s.nodes) {
        d.addValue(n.id);
        d.addValue(n.stream.size());
        d.add(n.stream.gyr.data(), n.stream.gyr.size() * sizeof(Eigen::Vector3d));
        d.add(n.stream.acc.data(), n.stream.acc.size() * sizeof(Eigen::Vector3d));
    }
    for (const NodeSyncReport& r : s.report.nodes) {
        d.addValue(static_cast<int>(r.location)); // the body step reads where each node sits
    }
    return d.hex();
}

std::string exact(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

} // namespace

const SynchronizedSession& ProcessedSession::requireSynced() const
{
    if (!synced) {
        if (syncFailure) {
            std::rethrow_exception(syncFailure);
        }
        throw Error("the session is not synchronized: " + syncError, session.folder());
    }
    return *synced;
}

ProcessedSession ProcessedSession::open(const std::filesystem::path& folder,
                                        const SyncParams& params, const Session::Progress& progress,
                                        const std::atomic<bool>* cancel, bool diskCache)
{
    const auto check = [cancel] {
        if (cancel != nullptr && cancel->load()) {
            throw Cancelled{};
        }
    };
    const Session::Progress reading = [&](std::size_t done, std::size_t total) {
        check();
        if (progress) {
            progress(done, total);
        }
    };
    ProcessedSession p{Session::open(folder, reading), {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
    p.cache = std::make_shared<ResultCache>(
        diskCache ? ProcessingFolder::cacheIn(p.session.folder()) : std::filesystem::path{});
    check();
    p.warnings = p.session.warnings();
    for (const SessionNode& node : p.session.nodes()) {
        p.calibrated.push_back(StreamCalibrator::apply(node.recording, node.calibration));
        p.inspections.push_back(RecordingInspection::of(node.recording));
        if (!p.calibrated.back().time.empty()) {
            p.range.end = std::max(p.range.end, p.calibrated.back().time.back());
        }
    }
    check();
    try {
        // The calibrated streams become the synchronizer's input: calibrated once. Should it
        // fail they are calibrated again below, for the nodes on their own clocks.
        SynchronizedSession synced =
            SessionSynchronizer(params, p.session.manifest().samplingRateHz)
                .run(SessionSynchronizer::inputsOf(p.session, std::move(p.calibrated)));
        p.calibrated.clear();
        const CalibratedStream& first = synced.nodes.front().stream;
        p.range = {first.time.front(), first.time.back()};
        for (std::string& w : synced.report.warningLines()) {
            p.warnings.push_back("synchronization: " + std::move(w));
        }
        p.sync = synced.report;
        p.inputDigest = digestOf(synced);
        p.synced = std::make_shared<const SynchronizedSession>(std::move(synced));
    } catch (const Error& e) {
        p.syncError = e.what();
        p.syncFailure = std::current_exception();
        p.warnings.push_back("not synchronized: " + p.syncError);
        p.calibrated.clear();
        for (const SessionNode& node : p.session.nodes()) {
            p.calibrated.push_back(StreamCalibrator::apply(node.recording, node.calibration));
        }
    }
    check();
    return p;
}

std::string ProcessedSession::orientationKey(const std::string& estimator) const
{
    return "orientations estimator=" + estimator + " code=" + std::string(processingVersion()) +
           " input=" + inputDigest;
}

std::string ProcessedSession::poseKey(const SessionPoseOptions& o)
{
    std::string key = "pose estimator=" + o.estimator +
                      " root=" + std::to_string(static_cast<int>(o.root)) +
                      " mounting=" + std::to_string(static_cast<int>(o.estimateMounting)) +
                      " hinge=" + std::to_string(static_cast<int>(o.hingeHeading));
    for (const auto& [id, c] : o.corrections) {
        if (!c.isZero()) {
            key += " node" + std::to_string(id) + "=" + exact(c.rollDeg) + "," + exact(c.pitchDeg) +
                   "," + exact(c.yawDeg);
        }
    }
    return key;
}

std::shared_ptr<const SessionPose> ProcessedSession::pose(const SessionPoseOptions& options,
                                                          ResultCache::From* from) const
{
    const SynchronizedSession& s = requireSynced();
    ResultCache::From source = ResultCache::From::Computed;
    // The in-memory poses are this session's alone (its digest is fixed), so their key is the
    // options'.
    const std::string poseKey = ProcessedSession::poseKey(options);
    if (auto known = cache ? cache->pose(poseKey) : nullptr) {
        if (from != nullptr) {
            *from = ResultCache::From::Memory;
        }
        return known;
    }
    std::shared_ptr<const ResultCache::Tracks> tracks;
    const std::string key = orientationKey(options.estimator);
    const bool reusable = options.estimateMounting && cache;
    if (reusable) {
        tracks = cache->tracks(options.estimator, key, &source);
        // A file for this key has the right shape; checked anyway, so a wrong one is a miss.
        const bool fits = tracks && tracks->size() == s.nodes.size() &&
                          std::all_of(tracks->begin(), tracks->end(), [&](const auto& t) {
                              return t.size() == s.nodes.front().stream.size();
                          });
        if (!fits) {
            tracks.reset();
            source = ResultCache::From::Computed;
        }
    }
    const SessionManifest& manifest = session.manifest();
    auto computed = std::make_shared<const SessionPose>(
        tracks ? SessionPose::fromOrientations(s, manifest, options, *tracks)
               : SessionPose::run(s, manifest, options));
    if (cache) {
        if (reusable && !tracks) {
            cache->putTracks(options.estimator, key,
                             std::make_shared<const ResultCache::Tracks>(computed->orientations));
        }
        cache->putPose(poseKey, computed);
    }
    if (from != nullptr) {
        *from = source;
    }
    return computed;
}

} // namespace inertialab
