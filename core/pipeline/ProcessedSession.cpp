#include "core/pipeline/ProcessedSession.h"

#include "core/Error.h"
#include "core/calibration/StreamCalibrator.h"

#include <algorithm>

namespace inertialab {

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
                                        const std::atomic<bool>* cancel)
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
    ProcessedSession p{Session::open(folder, reading), {}, {}, {}, {}, {}, {}, {}, {}};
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

} // namespace inertialab
