// inertialab-cli render-video: the synthetic lab videos of a simulated session (docs/video.md).
#include "app/cli/Commands.h"
#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/session/SessionManifest.h"
#include "core/simulate/GroundTruth.h"
#include "core/video/FrameCounterStamp.h"
#include "core/video/VideoWriter.h"

#include "scene/LabSceneRenderer.h"
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace inertialab::cli {

int runRenderVideo(const RenderVideoOptions& options)
{
    const std::filesystem::path folder = options.session.filename() == "session.json"
                                             ? options.session.parent_path()
                                             : options.session;
    const std::filesystem::path manifestFile = folder / "session.json";
    SessionManifest manifest = SessionManifest::load(manifestFile);
    if (!GroundTruth::existsIn(folder)) {
        throw SessionError("render-video draws the simulator's ground truth, and this session "
                           "has no ground_truth/ folder.",
                           folder);
    }
    const GroundTruth truth = GroundTruth::load(folder);
    const BodyModel model(manifest.segmentLengths);
    const double truthEndS = static_cast<double>(truth.frames()) / truth.rateHz();

    Eigen::Vector3d hipMin = truth.rootAt(0.0);
    Eigen::Vector3d hipMax = hipMin;
    for (std::size_t f = 0; f < truth.frames(); ++f) {
        const Eigen::Vector3d r = truth.rootAt(static_cast<double>(f) / truth.rateHz());
        hipMin = hipMin.cwiseMin(r);
        hipMax = hipMax.cwiseMax(r);
    }
    const double aspect = static_cast<double>(options.width) / options.height;
    const std::vector<LabCamera> cameras = LabCameraRig::frontAndSide(hipMin, hipMax, aspect);

    LabSceneRenderer renderer(model, options.width, options.height);
    renderer.setRoom(hipMin, hipMax);
    std::filesystem::create_directories(folder / "videos");

    nlohmann::json written = nlohmann::json::array();
    for (const LabCamera& camera : cameras) {
        const bool front = camera.view == "front";
        if ((front && !options.front) || (!front && !options.side)) {
            continue;
        }
        const double offsetS = front ? options.frontOffsetS : options.sideOffsetS;
        const auto offset = static_cast<TimeNs>(std::llround(offsetS * 1e9));
        // From the camera's start to a moment after the truth ends.
        const auto frames = static_cast<int>(
            std::ceil((truthEndS + options.tailS - offsetS) * options.framesPerSecond));
        const std::string relative = "videos/" + camera.view + ".mp4";
        VideoWriter::Settings settings;
        settings.width = options.width;
        settings.height = options.height;
        settings.framesPerSecond = options.framesPerSecond;
        settings.keyframeIntervalS = options.keyframeIntervalS;
        settings.quality = options.quality;
        VideoWriter writer(folder / relative, settings);
        renderer.setCamera(camera);
        const auto started = std::chrono::steady_clock::now();
        int reported = -1;
        for (int k = 0; k < frames; ++k) {
            const TimeNs t = offset + static_cast<TimeNs>(std::llround(
                                          static_cast<double>(k) * 1e9 / options.framesPerSecond));
            const double ts = toSeconds(t);
            BodyPose pose;
            pose.root = truth.rootAt(ts);
            for (Segment s : kAllSegments) {
                pose[s] = truth.segmentAt(s, ts);
            }
            VideoFrame frame = renderer.render(pose, camera.view + "  " + manifest.subjectId +
                                                         "  session " + formatTime(t));
            FrameCounterStamp::draw(frame, k);
            writer.write(frame);
            const int percent = 100 * (k + 1) / frames;
            if (!options.json && percent / 10 != reported / 10) {
                std::cerr << "  " << camera.view << ": " << percent << "% (" << (k + 1) << " of "
                          << frames << " frames)\n";
                reported = percent;
            }
        }
        writer.finish();
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::erase_if(manifest.videos,
                      [&](const ManifestVideo& v) { return v.view == camera.view; });
        manifest.videos.push_back({camera.view, relative, offset});
        written.push_back(
            {{"view", camera.view},
             {"file", relative},
             {"offset_ns", offset},
             {"frames", frames},
             {"frames_per_second", options.framesPerSecond},
             {"width", options.width},
             {"height", options.height},
             {"camera_position_m", {camera.position.x(), camera.position.y(), camera.position.z()}},
             {"render_s", seconds}});
    }
    // The manifest names the videos with their true offsets; ground_truth keeps them too, for
    // tests that set a wrong offset and align again.
    AtomicFile::write(manifestFile, manifest.toJson().dump(2) + "\n");
    const nlohmann::json record = {{"videos", written}};
    AtomicFile::write(folder / "ground_truth" / "videos.json", record.dump(2) + "\n");
    if (options.json) {
        std::cout << record.dump(2) << '\n';
    } else {
        for (const auto& v : written) {
            std::cout << v["file"].get<std::string>() << ": " << v["frames"].get<int>()
                      << " frames, first frame at session time "
                      << formatTime(v["offset_ns"].get<TimeNs>()) << " ("
                      << v["render_s"].get<double>() << " s)\n";
        }
    }
    return 0;
}

void addRenderVideoCommand(CLI::App& app, Runner& selected)
{
    auto render = std::make_shared<RenderVideoOptions>();
    auto onlyFront = std::make_shared<bool>(false);
    auto onlySide = std::make_shared<bool>(false);
    auto* renderCmd = app.add_subcommand(
        "render-video", "Film a simulated session's ground truth with the lab's front and side "
                        "cameras: H.264 videos with a burned-in frame counter (docs/video.md)");
    renderCmd->add_option("SESSION", render->session, "Session folder with ground_truth/")
        ->required();
    renderCmd->add_option("--width", render->width, "Picture width, pixels (even)")
        ->capture_default_str()
        ->check(CLI::Range(64, 3840));
    renderCmd->add_option("--height", render->height, "Picture height, pixels (even)")
        ->capture_default_str()
        ->check(CLI::Range(64, 2160));
    renderCmd->add_option("--fps", render->framesPerSecond, "Frames per second")
        ->capture_default_str()
        ->check(CLI::Range(1, 240));
    renderCmd
        ->add_option("--front-offset", render->frontOffsetS,
                     "Session time of the front video's first frame, s (negative: before the "
                     "sensors)")
        ->capture_default_str();
    renderCmd->add_option("--side-offset", render->sideOffsetS, "The same for the side video, s")
        ->capture_default_str();
    renderCmd->add_option("--keyframe", render->keyframeIntervalS, "Keyframe interval, s")
        ->capture_default_str()
        ->check(CLI::Range(0.04, 60.0));
    renderCmd->add_option("--crf", render->quality, "x264 quality (lower is better)")
        ->capture_default_str()
        ->check(CLI::Range(0, 51));
    renderCmd->add_flag("--front-only", *onlyFront, "Render the front camera only");
    renderCmd->add_flag("--side-only", *onlySide, "Render the side camera only");
    renderCmd->add_flag("--json", render->json, "Print a JSON object");
    renderCmd->callback([render, onlyFront, onlySide, &selected] {
        selected = [render, onlyFront, onlySide] {
            if ((render->width % 2) != 0 || (render->height % 2) != 0) {
                throw Error("--width and --height must be even (H.264's 4:2:0).");
            }
            render->front = !*onlySide;
            render->side = !*onlyFront;
            return runRenderVideo(*render);
        };
    });
}

} // namespace inertialab::cli
