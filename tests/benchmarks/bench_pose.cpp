// The body step's speed. Target (issue 6): a 10-minute session's PoseTrack in under 1 s.
// Run: build/release/tests/bench_pose
#include "core/body/SessionPose.h"
#include "core/calibration/NodeCalibration.h"
#include "core/calibration/StreamCalibrator.h"
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/SessionSimulator.h"

#include <benchmark/benchmark.h>

using namespace inertialab;

namespace {

/// ADL 4 repeated for 10 minutes (as bench_simulator), calibrated and synchronized once.
const SynchronizedSession& tenMinutes()
{
    static const SynchronizedSession session = [] {
        SimulationOptions options;
        options.seed = 1;
        const SessionSimulator sim(options);
        ManifestProtocol protocol;
        protocol.repetitions = 31;
        std::vector<SimulatedNode> nodes = sim.plan();
        const BodyModel model(options.lengths);
        const ProceduralMotion motion =
            AdlLibrary::build(4, model, SessionSimulator::leadInS(nodes), protocol);
        sim.record(motion, nodes);
        std::vector<SyncInput> inputs;
        for (const SimulatedNode& n : nodes) {
            SyncInput in;
            in.id = n.id;
            in.location = n.location;
            in.file = "node" + std::to_string(n.id) + ".csv";
            in.stream = StreamCalibrator::apply(n.raw, NodeCalibration::factory());
            in.firstCounter = n.raw.counter.front();
            inputs.push_back(std::move(in));
        }
        return SessionSynchronizer().run(std::move(inputs));
    }();
    return session;
}

/// Orientation (every node, both cores) and body together, as the workbench runs them.
void BM_PoseTrackTenMinutes(benchmark::State& state)
{
    const SynchronizedSession& s = tenMinutes();
    SessionPoseOptions options;
    options.estimator = state.range(0) == 0 ? "smoother" : "filter";
    for (auto _ : state) {
        benchmark::DoNotOptimize(SessionPose::run(s, SessionManifest{}, options));
    }
    state.counters["frames"] = static_cast<double>(s.nodes.front().stream.size());
}

/// The body step alone, from orientations already estimated.
void BM_BodyTrackerTenMinutes(benchmark::State& state)
{
    const SynchronizedSession& s = tenMinutes();
    const SessionPose estimated = SessionPose::run(s, SessionManifest{}, {});
    std::vector<BodyTrackerNode> nodes;
    for (std::size_t k = 0; k < s.nodes.size(); ++k) {
        BodyTrackerNode n;
        n.id = s.nodes[k].id;
        n.location = s.report.nodes[k].location;
        n.orientation = &estimated.orientations[k];
        n.gravityAtStanding = s.nodes[k].stream.acc.front();
        nodes.push_back(n);
    }
    BodyTrackerParams params;
    params.root = state.range(0) == 0 ? RootMotion::FixedHip : RootMotion::FootContact;
    const BodyModel model;
    for (auto _ : state) {
        benchmark::DoNotOptimize(BodyTracker::track(model, nodes, 50.0, params));
    }
}

} // namespace

BENCHMARK(BM_PoseTrackTenMinutes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BodyTrackerTenMinutes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
