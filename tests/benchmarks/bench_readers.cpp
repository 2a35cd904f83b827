// Reader throughput. The target: a 24 h, 50 Hz node file (4.32 M rows) parses in < 2 s.
// Run: build/release/tests/bench_readers --benchmark_filter=Day
#include "core/io/ShimmerCsvReader.h"
#include "core/io/TextFile.h"
#include "tests/support/SyntheticRecording.h"

#include <benchmark/benchmark.h>
#include <cstdlib>
#include <filesystem>

using namespace inertialab;

namespace {

/// Writes (once) a SHIMMER CSV of `seconds` at 50 Hz with realistic noisy values.
std::filesystem::path fixture(double seconds)
{
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() /
        ("inertialab_bench_" + std::to_string(static_cast<long>(seconds)) + "s.csv");
    if (!std::filesystem::exists(file)) {
        test::SyntheticRecording rec(50.0, 77);
        rec.hold({2048, 2048, 2311, 1843, 1843, 1843}, seconds, 40.0);
        test::SyntheticRecording::writeCsv(rec.stream(), file);
    }
    return file;
}

void readFile(benchmark::State& state, double seconds)
{
    const std::filesystem::path file = fixture(seconds);
    std::size_t rows = 0;
    for (auto _ : state) {
        const NodeRecording r = ShimmerCsvReader().read(file);
        rows = r.size();
        benchmark::DoNotOptimize(rows);
    }
    state.counters["rows"] = static_cast<double>(rows);
    state.counters["rows_per_s"] = benchmark::Counter(
        static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate);
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(std::filesystem::file_size(file)));
}

void BM_ShimmerCsv_Minute(benchmark::State& state)
{
    readFile(state, 60.0);
}
void BM_ShimmerCsv_Day(benchmark::State& state)
{
    readFile(state, 86400.0);
}

} // namespace

BENCHMARK(BM_ShimmerCsv_Minute)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShimmerCsv_Day)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_MAIN();
