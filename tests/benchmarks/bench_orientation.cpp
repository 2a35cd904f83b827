// Orientation estimator throughput on one core (issue 5 targets: single >= 20 M samples/s,
// optimal >= 10 M samples/s, filter >= 3.5 M samples/s), and a 24 h, 10-node session through
// the smoother on every core (target: under 30 s).
// Run: build/release/tests/bench_orientation
#include "core/orientation/EstimatorRegistry.h"
#include "core/orientation/SessionOrientation.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <random>

using namespace inertialab;

namespace {

/// A minute of 50 Hz motion-like data: smooth rates up to ~200 deg/s, gravity plus noise.
struct Data {
    std::vector<Eigen::Vector3d> gyr;
    std::vector<Eigen::Vector3d> acc;
};

const Data& data()
{
    static const Data d = [] {
        Data out;
        std::mt19937_64 rng(3);
        std::normal_distribution<double> noise(0.0, 0.05);
        for (int k = 0; k < 1'000'000; ++k) {
            const double t = k * 0.02;
            out.gyr.emplace_back(3.0 * std::sin(1.3 * t), 2.0 * std::sin(0.7 * t + 1),
                                 1.5 * std::cos(0.4 * t));
            out.acc.emplace_back(noise(rng), noise(rng), 9.81 + noise(rng));
        }
        return out;
    }();
    return d;
}

void runEstimator(benchmark::State& state, const std::string& id)
{
    const Data& d = data();
    auto e = EstimatorRegistry::create(id, 0.02);
    for (auto _ : state) {
        e->reset(Eigen::Quaterniond::Identity());
        for (std::size_t i = 0; i < d.gyr.size(); ++i) {
            e->update(d.gyr[i], d.acc[i]);
        }
        benchmark::DoNotOptimize(e->orientation());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(d.gyr.size()));
}

void BM_Single(benchmark::State& state)
{
    runEstimator(state, "single");
}
void BM_Optimal(benchmark::State& state)
{
    runEstimator(state, "optimal");
}
void BM_Exact(benchmark::State& state)
{
    runEstimator(state, "exact");
}
void BM_Filter(benchmark::State& state)
{
    runEstimator(state, "filter");
}

void BM_Smoother(benchmark::State& state)
{
    // A recording at once (the smoother looks ahead): 1 M samples per iteration.
    const Data& d = data();
    auto e = EstimatorRegistry::create("smoother", 0.02);
    for (auto _ : state) {
        benchmark::DoNotOptimize(e->track(d.gyr, d.acc, Eigen::Quaterniond::Identity()));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(d.gyr.size()));
}

void BM_SmootherSession24h(benchmark::State& state)
{
    // Ten nodes, 24 h at 50 Hz each (4.32 M samples): a minute still, then motion that stops
    // for 10 s every 5 minutes, so the smoother has rests to learn the bias from.
    constexpr std::size_t kSamples = std::size_t{24} * 3600 * 50;
    std::vector<std::vector<Eigen::Vector3d>> gyr(10);
    std::vector<std::vector<Eigen::Vector3d>> acc(10);
    std::mt19937_64 rng(9);
    std::normal_distribution<double> noise(0.0, 0.05);
    for (std::size_t n = 0; n < 10; ++n) {
        gyr[n].reserve(kSamples);
        acc[n].reserve(kSamples);
        for (std::size_t k = 0; k < kSamples; ++k) {
            const double t = static_cast<double>(k) * 0.02;
            const bool still = t < 60 || std::fmod(t, 300.0) < 10.0;
            const double m = still ? 0.0 : 1.0;
            gyr[n].emplace_back(m * 2.0 * std::sin(1.3 * t + static_cast<double>(n)),
                                m * 1.5 * std::sin(0.7 * t + 1), m * std::cos(0.4 * t));
            acc[n].emplace_back(noise(rng), noise(rng), 9.81 + noise(rng));
        }
    }
    std::vector<NodeSignals> nodes;
    for (std::size_t n = 0; n < 10; ++n) {
        nodes.push_back({static_cast<int>(n + 1), &gyr[n], &acc[n]});
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(SessionOrientation::run(nodes, "smoother", 50.0));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 10 *
                            static_cast<std::int64_t>(kSamples));
}

} // namespace

BENCHMARK(BM_Single)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Optimal)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Exact)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Filter)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smoother)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmootherSession24h)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
