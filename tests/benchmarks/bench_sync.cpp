// Synchronization throughput. Target (issue 4): a 24 h, 10-node session synchronizes in under
// 10 s (reading and calibrating the files are benchmarked in bench_readers).
// Run: build/release/tests/bench_sync
#include "core/io/CounterClock.h"
#include "core/sync/SessionSynchronizer.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <numbers>
#include <random>

using namespace inertialab;

namespace {

constexpr double kRateHz = 50.0;
constexpr double kPeriodTicks = 655.36;

/// Ten nodes over `hours`: still with noise and bias, and every minute the whole body makes a
/// 2 s movement (a minimum-jerk turn of 60 degrees about a node's own axis). Each node starts
/// at its own slot after a common counter reset, as the simulator's do.
std::vector<SyncInput> dayOfNodes(double hours, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.29 * std::numbers::pi / 180.0);
    std::uniform_int_distribution<int> startSlot(0, 1350);
    const auto total = static_cast<std::int64_t>(hours * 3600.0 * kRateHz);
    std::vector<SyncInput> nodes;
    for (int id = 1; id <= 10; ++id) {
        SyncInput in;
        in.id = id;
        in.location = kThesisBodyLocations[static_cast<std::size_t>(id - 1)];
        in.file = "nodes/node" + std::to_string(id) + ".csv";
        const std::int64_t first = 100 + startSlot(rng);
        const Eigen::Vector3d axis = Eigen::Vector3d::Random().normalized();
        const Eigen::Vector3d bias = Eigen::Vector3d::Random() * 0.003;
        in.stream.reserve(static_cast<std::size_t>(total - first));
        const auto ticks0 = static_cast<std::int64_t>(std::floor(first * kPeriodTicks));
        in.firstCounter = static_cast<std::uint16_t>(ticks0 & 0xFFFF);
        for (std::int64_t slot = first; slot < total; ++slot) {
            const auto ticks = static_cast<std::int64_t>(std::floor(slot * kPeriodTicks));
            in.stream.time.push_back(CounterClock::ticksToNs(ticks - ticks0));
            // A movement in the first 2 s of every minute after the first 40 s.
            const double t = static_cast<double>(slot) / kRateHz;
            const double u = (std::fmod(t, 60.0) - 0.0) / 2.0;
            double rate = 0.0;
            if (t > 40.0 && u > 0.0 && u < 1.0) {
                rate = (60.0 * std::numbers::pi / 180.0) / 2.0 * 30.0 * u * u * (1 - u) * (1 - u);
            }
            in.stream.acc.emplace_back(0.0, 0.0, 9.81);
            in.stream.gyr.emplace_back(rate * axis + bias +
                                       Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
        }
        nodes.push_back(std::move(in));
    }
    return nodes;
}

void BM_SynchronizeDay(benchmark::State& state)
{
    const auto hours = static_cast<double>(state.range(0));
    const std::vector<SyncInput> day = dayOfNodes(hours, 7);
    std::size_t samples = 0;
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<SyncInput> copy = day;
        state.ResumeTiming();
        const SynchronizedSession out = SessionSynchronizer({}, kRateHz).run(std::move(copy));
        samples = out.nodes.size() * out.nodes.front().stream.size();
        benchmark::DoNotOptimize(samples);
    }
    state.counters["hours"] = hours;
    state.counters["synchronized_samples"] = static_cast<double>(samples);
}

} // namespace

BENCHMARK(BM_SynchronizeDay)->Arg(1)->Arg(24)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
