// Video decoding speed. Target (issue 8): a seek to any frame of a 720p H.264 video with a
// keyframe every 2 s in under 30 ms at p95.
// Run: build/release/tests/bench_video [--benchmark_filter=...]
// INERTIALAB_BENCH_VIDEO=FILE measures that file instead of a generated one (e.g. the demo's
// videos/front.mp4).
#include "core/video/VideoReader.h"
#include "tests/support/CountedVideo.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cstdlib>
#include <random>

using namespace inertialab;

namespace {

/// 60 s of 1280x720 at 30 fps, a keyframe every 2 s: a moving gradient (harder for the
/// decoder than the lab scene).
std::filesystem::path video()
{
    if (const char* file = std::getenv("INERTIALAB_BENCH_VIDEO")) {
        return file;
    }
    static const std::filesystem::path generated = [] {
        const auto file = std::filesystem::temp_directory_path() / "inertialab-bench-720p.mp4";
        if (!std::filesystem::exists(file)) {
            VideoWriter::Settings s;
            test::writeCountedVideo(file, s, 60 * 30);
        }
        return file;
    }();
    return generated;
}

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

/// Jumps to random frames, as scrubbing does (no frame twice in a row from the cache).
void randomSeek(benchmark::State& state)
{
    VideoReader::Options options;
    options.decoderThreads = static_cast<int>(state.range(0));
    VideoReader reader(video(), options);
    std::mt19937 random(1);
    std::uniform_int_distribution<std::size_t> anyFrame(0, reader.info().frames - 1);
    std::vector<double> ms;
    for (auto _ : state) {
        const std::size_t i = anyFrame(random);
        const auto start = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(reader.frame(i));
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    state.counters["p50_ms"] = percentile(ms, 0.5);
    state.counters["p95_ms"] = percentile(ms, 0.95);
    state.counters["max_ms"] = percentile(ms, 1.0);
    state.counters["width"] = reader.info().width;
    state.counters["decoded_per_seek"] = static_cast<double>(reader.statistics().decodedFrames) /
                                         static_cast<double>(state.iterations());
}
BENCHMARK(randomSeek)->Arg(1)->Arg(2)->Iterations(300)->Unit(benchmark::kMillisecond);

/// Playing: every frame in turn.
void playForward(benchmark::State& state)
{
    VideoReader reader(video());
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(reader.frame(i));
        i = (i + 1) % reader.info().frames;
    }
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(playForward)->Iterations(900)->Unit(benchmark::kMillisecond);

/// Opening: reading every packet's timestamp.
void openAndIndex(benchmark::State& state)
{
    for (auto _ : state) {
        VideoReader reader(video());
        benchmark::DoNotOptimize(reader.info().frames);
    }
}
BENCHMARK(openAndIndex)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
