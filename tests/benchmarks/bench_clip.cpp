// Clip export's stages one at a time (issue 9: a 1280x720 clip at least 2x real time, so a
// 30 fps frame in under 16.7 ms of wall time, on 2 cores). The stages run on three threads
// (ClipExporter), so what matters is the slowest stage and the CPU they take together.
// Run under a display: xvfb-run -a build/release/tests/bench_clip [--benchmark_filter=...]
// INERTIALAB_BENCH_VIDEO=FILE decodes that file instead of a generated one.
#include "core/video/ClipLayout.h"
#include "core/video/VideoReader.h"
#include "core/video/VideoWriter.h"
#include "tests/support/CountedVideo.h"

#include "scene/ClipRenderer.h"
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdlib>

using namespace inertialab;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

ClipLayout gridLayout()
{
    return ClipLayout::make(kWidth, kHeight, 2, ClipLayout::Arrangement::Grid);
}

std::vector<BodyAvatar::NodeBox> tenNodes(const BodyModel& model)
{
    const std::vector<BodyLocation> locations(kThesisBodyLocations.begin(),
                                              kThesisBodyLocations.end());
    return BodyAvatar::boxesFor(
        locations, model,
        std::vector<Eigen::Quaterniond>(locations.size(), Eigen::Quaterniond::Identity()));
}

/// A walking-like pose at `t` seconds: the legs and arms swing, the hip moves forward.
BodyPose poseAt(double t)
{
    BodyPose pose;
    const double swing = 0.5 * std::sin(2.0 * 3.14159265 * t);
    const Eigen::Vector3d left = Eigen::Vector3d::UnitY();
    pose[Segment::RightThigh] = Eigen::Quaterniond(Eigen::AngleAxisd(swing, left));
    pose[Segment::LeftThigh] = Eigen::Quaterniond(Eigen::AngleAxisd(-swing, left));
    pose[Segment::RightUpperArm] = Eigen::Quaterniond(Eigen::AngleAxisd(-swing, left));
    pose[Segment::LeftUpperArm] = Eigen::Quaterniond(Eigen::AngleAxisd(swing, left));
    pose.root = Eigen::Vector3d(0.8 * t, 0.0, 0.95);
    return pose;
}

std::array<bool, kSegmentCount> allTracked()
{
    std::array<bool, kSegmentCount> tracked{};
    tracked.fill(true);
    return tracked;
}

/// Making the renderer: the first frame's share of a clip's fixed cost.
void rendererSetup(benchmark::State& state)
{
    const BodyModel model;
    for (auto _ : state) {
        ClipRenderer renderer(model, allTracked(), tenNodes(model), gridLayout(), kWidth, kHeight);
        benchmark::DoNotOptimize(renderer.render(poseAt(0.0), "0:00.000", 0.0));
    }
}
BENCHMARK(rendererSetup)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->Iterations(5);

/// One frame of the avatar's pane, drawn and read back into the clip's picture.
void renderFrame(benchmark::State& state)
{
    const BodyModel model;
    ClipRenderer renderer(model, allTracked(), tenNodes(model), gridLayout(), kWidth, kHeight);
    double t = 0.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(renderer.render(poseAt(t), "0:00.000", t / 10.0));
        t += 1.0 / 30.0;
    }
}
BENCHMARK(renderFrame)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime()
    ->MinTime(3.0);

/// Times writing the frames in turn (the encoder's own threads included), to a file removed
/// afterwards. Frames: VideoFrame (RGB, converted by the writer) or YuvFrame.
template <typename Frame>
void encodeInTurn(benchmark::State& state, const VideoWriter::Settings& settings,
                  const std::vector<Frame>& frames)
{
    const auto file = std::filesystem::temp_directory_path() / "inertialab-bench-encode.mp4";
    VideoWriter writer(file, settings);
    std::size_t k = 0;
    for (auto _ : state) {
        writer.write(frames[k]);
        k = (k + 1) % frames.size();
    }
    writer.finish();
    std::filesystem::remove(file);
}

/// Encoding one 1280x720 frame (the encoder's own threads included).
void encodeFrame(benchmark::State& state, const char* preset)
{
    VideoWriter::Settings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.preset = preset;
    // A moving gradient, drawn before timing: every frame differs, as a clip's do.
    std::vector<VideoFrame> frames(30, VideoFrame(kWidth, kHeight));
    for (std::size_t k = 0; k < frames.size(); ++k) {
        for (int y = 0; y < kHeight; ++y) {
            for (int x = 0; x < kWidth; ++x) {
                std::uint8_t* p = frames[k].pixel(x, y);
                p[0] = static_cast<std::uint8_t>(x + static_cast<int>(k));
                p[1] = static_cast<std::uint8_t>(y + 2 * static_cast<int>(k));
                p[2] = static_cast<std::uint8_t>(x + y);
            }
        }
    }
    encodeInTurn(state, settings, frames);
}
/// Encoding one 1280x720 frame given in YUV 4:2:0 (no conversion), as clips are.
void encodeYuvFrame(benchmark::State& state)
{
    VideoWriter::Settings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.preset = "ultrafast";
    std::vector<YuvFrame> frames(30, YuvFrame(kWidth, kHeight));
    for (std::size_t k = 0; k < frames.size(); ++k) {
        for (std::size_t i = 0; i < frames[k].y.size(); ++i) {
            frames[k].y[i] = static_cast<std::uint8_t>(16 + (i + 3 * k) % 200);
        }
    }
    encodeInTurn(state, settings, frames);
}
BENCHMARK(encodeYuvFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK_CAPTURE(encodeFrame, superfast, "superfast")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK_CAPTURE(encodeFrame, ultrafast, "ultrafast")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

std::filesystem::path video()
{
    if (const char* file = std::getenv("INERTIALAB_BENCH_VIDEO")) {
        return file;
    }
    auto file = std::filesystem::temp_directory_path() / "inertialab-bench-720p.mp4";
    if (!std::filesystem::exists(file)) {
        test::writeCountedVideo(file, VideoWriter::Settings{}, 60 * 30);
    }
    return file;
}

/// Decoding the next frame of a 720p video straight to its pane's size in the grid, as RGB
/// (the workbench's frame()) or in YUV 4:2:0 as a clip is put together (frameYuv()).
template <bool Yuv> void decodeToPane(benchmark::State& state)
{
    VideoReader reader(video());
    const PixelRect pane = gridLayout().videos.front();
    reader.setOutputSize(pane.width & ~1, pane.width * 9 / 16 & ~1);
    std::size_t i = 0;
    for (auto _ : state) {
        if constexpr (Yuv) {
            benchmark::DoNotOptimize(reader.frameYuv(i));
        } else {
            benchmark::DoNotOptimize(reader.frame(i));
        }
        i = (i + 1) % reader.info().frames;
    }
}
BENCHMARK(decodeToPane<false>)
    ->Name("decodeToPane")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(decodeToPane<true>)
    ->Name("decodeToPaneYuv")
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

/// Opening a video: reading its index (every packet) and its first frame.
void openVideo(benchmark::State& state)
{
    for (auto _ : state) {
        VideoReader reader(video());
        benchmark::DoNotOptimize(reader.frame(0));
    }
}
BENCHMARK(openVideo)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

} // namespace

BENCHMARK_MAIN();
