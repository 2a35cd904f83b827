// The CSV export's own cost. Target (issue 24): a 10-minute session's joint angles in under 1 s
// beyond its processing. Run: build/release/tests/bench_export
#include "core/export/CsvExport.h"
#include "core/simulate/SessionSimulator.h"

#include <benchmark/benchmark.h>
#include <filesystem>

using namespace inertialab;

namespace {

/// ADL 4 repeated for 10 minutes (as bench_pose), written, opened and its body computed once.
struct TenMinutes {
    std::filesystem::path folder;
    ProcessedSession session;
    std::shared_ptr<const SessionPose> pose;
};

const TenMinutes& tenMinutes()
{
    static const TenMinutes s = [] {
        SimulationOptions options;
        options.adl = 4;
        options.seed = 1;
        options.repetitions = 31;
        const std::filesystem::path folder =
            std::filesystem::temp_directory_path() / "inertialab-bench-export";
        std::filesystem::remove_all(folder);
        SessionSimulator(options).write(folder);
        ProcessedSession session = ProcessedSession::open(folder, SyncParams{}, {}, nullptr, false);
        auto pose = session.pose({});
        return TenMinutes{folder, std::move(session), std::move(pose)};
    }();
    return s;
}

void BM_CsvExportTenMinutes(benchmark::State& state)
{
    const TenMinutes& s = tenMinutes();
    CsvExportOptions options;
    options.what = static_cast<ExportWhat>(state.range(0));
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::string text = CsvExport::text(s.session, s.pose.get(), options);
        bytes = text.size();
        benchmark::DoNotOptimize(text.data());
    }
    state.SetLabel(std::string(toKey(options.what)));
    state.counters["MB"] = static_cast<double>(bytes) / 1e6;
    state.counters["frames"] = static_cast<double>(s.pose->pose.size());
}

} // namespace

BENCHMARK(BM_CsvExportTenMinutes)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
