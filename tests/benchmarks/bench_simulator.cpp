// Simulator throughput. Target (issue 3): a 10-minute, 10-node session in under 5 s.
// Run: build/release/tests/bench_simulator
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/SessionSimulator.h"

#include <benchmark/benchmark.h>
#include <filesystem>

using namespace inertialab;

namespace {

/// ADL 4 (walking and turning: the most motion per second) repeated until it lasts 10 minutes.
void BM_TenMinuteTenNodeSession(benchmark::State& state)
{
    SimulationOptions options;
    options.seed = 1;
    const SessionSimulator sim(options);
    ManifestProtocol protocol;
    protocol.repetitions = 31;
    std::vector<SimulatedNode> planned = sim.plan();
    const BodyModel model(options.lengths);
    const ProceduralMotion motion =
        AdlLibrary::build(4, model, SessionSimulator::leadInS(planned), protocol);
    std::size_t samples = 0;
    for (auto _ : state) {
        std::vector<SimulatedNode> nodes = planned;
        sim.record(motion, nodes);
        samples = 0;
        for (const SimulatedNode& n : nodes) {
            samples += n.raw.size();
        }
        benchmark::DoNotOptimize(samples);
    }
    state.counters["motion_s"] = motion.duration();
    state.counters["samples"] = static_cast<double>(samples);
}

/// A whole session folder written to disk (calibration recordings and their estimation, node
/// files, ground truth): ADL 9, five stair climbs, about 2.7 minutes.
void BM_WriteAdl9Session(benchmark::State& state)
{
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / "inertialab_bench_session";
    SimulationOptions options;
    options.adl = 9; // stairs, 5 repetitions
    for (auto _ : state) {
        std::filesystem::remove_all(folder);
        benchmark::DoNotOptimize(SessionSimulator(options).write(folder));
    }
    std::filesystem::remove_all(folder);
}

} // namespace

BENCHMARK(BM_TenMinuteTenNodeSession)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WriteAdl9Session)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_MAIN();
