// inertialab-cli: the workbench's science from the command line.
#include "app/cli/Commands.h"
#include "core/Error.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace {

int run(int argc, char** argv)
{
    using namespace inertialab::cli;
    CLI::App app{
        "InertiaLab command line: inspect sessions, calibrate nodes, analyse drift, synchronize."};
    app.require_subcommand(1);

    InspectOptions inspect;
    auto* inspectCmd = app.add_subcommand("inspect", "List a session's nodes with durations, "
                                                     "sample counts, timestamp gaps and clipping");
    inspectCmd->add_option("SESSION", inspect.session, "Session folder (or its session.json)")
        ->required();
    inspectCmd->add_flag("--json", inspect.json, "Print a JSON object (docs/cli.md)");

    CalibrateOptions calibrate;
    auto* calibrateCmd = app.add_subcommand(
        "calibrate", "Derive a node's calibration (thesis 5.1) from a recording of still poses");
    calibrateCmd->add_option("RECORDING", calibrate.recording, "Raw node file")->required();
    calibrateCmd->add_option("-o,--output", calibrate.output, "Calibration file to write")
        ->required();
    calibrateCmd->add_option("--rate", calibrate.rateHz, "Sampling rate, Hz")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    calibrateCmd->add_option("--min-still", calibrate.minStillS, "Shortest still pose, s")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    calibrateCmd->add_flag("--json", calibrate.json, "Print a JSON object (docs/cli.md)");

    DriftOptions drift;
    auto* driftCmd = app.add_subcommand(
        "drift", "Analyse a long static recording for drift (thesis 5.2, Table 5.1)");
    driftCmd->add_option("RECORDING", drift.recording, "Raw node file")->required();
    driftCmd->add_option("--calibration", drift.calibration,
                         "Node calibration file (default: factory sensitivities)");
    driftCmd->add_option("--rate", drift.rateHz, "Sampling rate, Hz")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    driftCmd->add_option("--window", drift.windowS, "First/last window compared, s")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    driftCmd->add_flag("--json", drift.json, "Print a JSON object (docs/cli.md)");

    SimulateOptions simulate;
    auto* simulateCmd = app.add_subcommand(
        "simulate", "Write a simulated session with ground truth (docs/simulator.md)");
    simulateCmd->add_option("--adl", simulate.adl, "Thesis ADL 1..10, or all")
        ->capture_default_str();
    simulateCmd->add_option("--seed", simulate.seed, "Random seed; same seed, same session")
        ->capture_default_str();
    simulateCmd
        ->add_option("--repetitions", simulate.repetitions,
                     "Repetitions of ADLs 1-9 or of a BVH clip (the protocol's 5)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    simulateCmd->add_option("--bvh", simulate.bvh, "Drive the body with a BVH clip instead")
        ->check(CLI::ExistingFile);
    simulateCmd->add_option("-o,--output", simulate.output, "Session folder to write")->required();
    simulateCmd->add_flag("--noiseless", simulate.noiseless,
                          "Ideal nodes: no noise, bias or drift");
    simulateCmd->add_flag("--no-calibration", simulate.noCalibration,
                          "Skip the calibration recordings (nodes use factory values)");
    simulateCmd
        ->add_option("--drop-rate", simulate.dropProbability,
                     "Chance per sample that a run of 1-5 samples is lost")
        ->check(CLI::Range(0.0, 0.1));
    simulateCmd->add_option("--clock-ppm", simulate.clockPpm, "Sigma of node clock error, ppm")
        ->check(CLI::Range(0.0, 1000.0));
    simulateCmd
        ->add_option("--near-falls", simulate.nearFalls,
                     "Near-falls (a trip or a slip, a recovery step, back to upright) added "
                     "at rests of ADLs 1, 2 and 4-9; at most one per repetition")
        ->check(CLI::Range(0, 1000));
    simulateCmd
        ->add_option("--falls", simulate.falls,
                     "Falls (a loss of balance to the floor, lying 3 s, getting up) added at "
                     "rests of ADLs 1, 2 and 4-9; with --near-falls at most one per repetition")
        ->check(CLI::Range(0, 1000));
    simulateCmd->add_flag(
        "--sway", simulate.sway,
        "The subject sways while standing still, as people do (docs/simulator.md)");
    simulateCmd->add_flag("--realistic", simulate.realistic,
                          "A subject who moves like people: --sway and segments setting off up "
                          "to 0.5 s apart (docs/simulator.md)");
    simulateCmd
        ->add_option("--stagger", simulate.staggerS,
                     "Segments set off up to this far apart when a movement starts, s")
        ->check(CLI::Range(0.0, 0.6));
    simulateCmd
        ->add_option("--trial", simulate.trial,
                     "A short laboratory trial (15-20 s, about 1 s of standing first) instead "
                     "of the protocol: near-fall, fall, adl (one repetition of --adl 1-9) or "
                     "standing")
        ->check(CLI::IsMember({"near-fall", "fall", "adl", "standing"}));
    simulateCmd
        ->add_option("--kind", simulate.kind,
                     "The trial's loss of balance: trip, slip, misstep or lateral (default: "
                     "drawn from the seed)")
        ->check(CLI::IsMember({"trip", "slip", "misstep", "lateral"}));
    simulateCmd
        ->add_option("--format", simulate.format,
                     "Node files: shimmer (SD-card logs, raw counts, free-running counters) or "
                     "consensys (Consensys exports, physical units, one shared clock)")
        ->capture_default_str()
        ->check(CLI::IsMember({"shimmer", "consensys"}));
    simulateCmd->add_option("--rate", simulate.rateHz, "Sampling rate, Hz")
        ->capture_default_str()
        ->check(CLI::Range(10.0, 1000.0));
    simulateCmd->add_flag("--json", simulate.json, "Print a JSON object");

    SimulateDriftOptions simulateDrift;
    auto* driftSimCmd = app.add_subcommand(
        "simulate-drift", "Write static overnight recordings of simulated nodes (thesis 5.2)");
    driftSimCmd->add_option("--hours", simulateDrift.hours, "Length, h")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 100.0));
    driftSimCmd->add_option("--seed", simulateDrift.seed, "Random seed")->capture_default_str();
    driftSimCmd->add_option("--nodes", simulateDrift.nodes, "Number of nodes")
        ->capture_default_str()
        ->check(CLI::Range(1, 10));
    driftSimCmd->add_option("-o,--output", simulateDrift.output, "Folder to write")->required();

    SyncOptions sync;
    AnnotationsOptions annotations;
    auto* annotationsCmd = app.add_subcommand(
        "annotations",
        "List, propose, import and export a session's annotations (docs/annotations.md)");
    annotationsCmd
        ->add_option("SESSION", annotations.session, "Session folder (or its session.json)")
        ->required();
    annotationsCmd
        ->add_option("--propose", annotations.propose,
                     "Add proposals as their own tier, replacing earlier ones: repetitions, "
                     "near-falls")
        ->check(CLI::IsMember({"repetitions", "near-falls"}));
    annotationsCmd->add_option("--import", annotations.imports, "Add an ELAN .eaf or a .csv file")
        ->check(CLI::ExistingFile);
    annotationsCmd->add_option("--export", annotations.exports,
                               "Write the annotations to a .eaf, .csv or .json file");
    annotationsCmd->add_flag("--no-save", annotations.noSave,
                             "Leave processing/annotations.json as it is");
    annotationsCmd->add_flag("--json", annotations.json, "Print a JSON object (docs/cli.md)");

    NearFallsOptions nearFalls;
    auto* nearFallsCmd = app.add_subcommand(
        "near-falls",
        "Find near-fall candidates from the back and waist nodes (docs/near-falls.md)");
    nearFallsCmd->add_option("SESSION", nearFalls.session, "Session folder (or its session.json)")
        ->required();
    nearFallsCmd
        ->add_option("--alpha-factor", nearFalls.alphaFactor,
                     "Trunk angular acceleration threshold, times the person's baseline")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 100.0));
    nearFallsCmd
        ->add_option("--alpha-floor", nearFalls.alphaFloorDegS2,
                     "Lowest trunk angular acceleration threshold, deg/s^2")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 100000.0));
    nearFallsCmd
        ->add_option("--baseline-percentile", nearFalls.baselinePercentile,
                     "Percentile of the trunk's movement that is the person's baseline, 0-1")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 0.999));
    nearFallsCmd->add_flag("--json", nearFalls.json, "Print a JSON object (docs/cli.md)");

    auto* syncCmd = app.add_subcommand(
        "sync", "Synchronize a session's nodes and remove their zero error (thesis 6.1)");
    syncCmd->add_option("SESSION", sync.session, "Session folder (or its session.json)")
        ->required();
    syncCmd->add_option("--reference", sync.reference,
                        "Location of the reference node, e.g. waist (the default), back");
    syncCmd->add_flag("--no-save", sync.noSave,
                      "Do not keep the report in SESSION/processing/sync.json");
    syncCmd->add_flag("--json", sync.json, "Print a JSON object (docs/cli.md)");

    BenchmarkBroadOptions broad;
    auto* benchmarkCmd =
        app.add_subcommand("benchmark", "Measure orientation estimators against a reference");
    benchmarkCmd->require_subcommand(1);
    auto* broadCmd = benchmarkCmd->add_subcommand(
        "broad", "Inclination RMSE per estimator on BROAD trials (HDF5), native and resampled");
    broadCmd->add_option("FILES", broad.files, "BROAD trial files (.hdf5)")->required();
    broadCmd->add_option("--rate", broad.rateHz, "Resample to about this rate, Hz")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    broadCmd
        ->add_option("--estimator", broad.estimators,
                     "Estimator ids, comma-separated (default: all)")
        ->delimiter(',');
    broadCmd->add_flag("--json", broad.json, "Print a JSON object (docs/cli.md)");
    BenchmarkSessionsOptions sessions;
    auto* sessionsCmd = benchmarkCmd->add_subcommand(
        "sessions", "Inclination RMSE per estimator and node on simulated sessions (ground truth)");
    sessionsCmd->add_option("SESSIONS", sessions.sessions, "Session folders with ground_truth/")
        ->required();
    sessionsCmd
        ->add_option("--estimator", sessions.estimators,
                     "Estimator ids, comma-separated (default: all)")
        ->delimiter(',');
    sessionsCmd->add_flag("--json", sessions.json, "Print a JSON object (docs/cli.md)");

    EvaluateOptions evaluate;
    auto* evaluateCmd = app.add_subcommand(
        "evaluate", "Segment orientation and joint-angle RMSE of a simulated session's pose");
    evaluateCmd->add_option("SESSION", evaluate.session, "Session folder with ground_truth/")
        ->required();
    evaluateCmd->add_option("--estimator", evaluate.estimator, "Estimator id")
        ->capture_default_str();
    evaluateCmd->add_option("--root", evaluate.root, "Root motion: fixed or feet")
        ->capture_default_str()
        ->check(CLI::IsMember({"fixed", "feet"}));
    evaluateCmd->add_flag("--thesis-mounting", evaluate.thesisMounting,
                          "Nominal straps, no calibration from standing (thesis 6.3.2)");
    evaluateCmd->add_flag("--no-hinge-heading", evaluate.noHingeHeading,
                          "Do not hold the headings together across knees and elbows");
    evaluateCmd->add_flag("--json", evaluate.json, "Print a JSON object (docs/cli.md)");

#ifdef INERTIALAB_HAVE_LAB_SCENE
    RenderVideoOptions render;
    auto* renderCmd = app.add_subcommand(
        "render-video", "Film a simulated session's ground truth with the lab's front and side "
                        "cameras: H.264 videos with a burned-in frame counter (docs/video.md)");
    renderCmd->add_option("SESSION", render.session, "Session folder with ground_truth/")
        ->required();
    renderCmd->add_option("--width", render.width, "Picture width, pixels (even)")
        ->capture_default_str()
        ->check(CLI::Range(64, 3840));
    renderCmd->add_option("--height", render.height, "Picture height, pixels (even)")
        ->capture_default_str()
        ->check(CLI::Range(64, 2160));
    renderCmd->add_option("--fps", render.framesPerSecond, "Frames per second")
        ->capture_default_str()
        ->check(CLI::Range(1, 240));
    renderCmd
        ->add_option("--front-offset", render.frontOffsetS,
                     "Session time of the front video's first frame, s (negative: before the "
                     "sensors)")
        ->capture_default_str();
    renderCmd->add_option("--side-offset", render.sideOffsetS, "The same for the side video, s")
        ->capture_default_str();
    renderCmd->add_option("--keyframe", render.keyframeIntervalS, "Keyframe interval, s")
        ->capture_default_str()
        ->check(CLI::Range(0.04, 60.0));
    renderCmd->add_option("--crf", render.quality, "x264 quality (lower is better)")
        ->capture_default_str()
        ->check(CLI::Range(0, 51));
    bool onlyFront = false;
    bool onlySide = false;
    renderCmd->add_flag("--front-only", onlyFront, "Render the front camera only");
    renderCmd->add_flag("--side-only", onlySide, "Render the side camera only");
    renderCmd->add_flag("--json", render.json, "Print a JSON object");

    ExportClipOptions clip;
    auto* clipCmd = app.add_subcommand(
        "export-clip", "Write an annotated clip: the videos, the avatar, a plot strip with a "
                       "moving cursor and the label, time and subject burned in (docs/clips.md)");
    clipCmd->add_option("SESSION", clip.session, "Session folder (or its session.json)")
        ->required();
    auto* byId = clipCmd->add_option("--annotation", clip.annotation, "The annotation's id");
    auto* byRange = clipCmd->add_option("--range", clip.range, "A:B, seconds on the timeline");
    auto* byTier = clipCmd->add_option("--tier", clip.tier,
                                       "Every annotation of the tier, one clip each, into the "
                                       "folder -o names");
    byId->excludes(byRange)->excludes(byTier);
    byRange->excludes(byTier);
    clipCmd->add_option("-o,--output", clip.output, "The .mp4 to write (a folder with --tier)")
        ->required();
    clipCmd->add_option("--width", clip.width, "Picture width, pixels (even)")
        ->capture_default_str()
        ->check(CLI::Range(320, 3840));
    clipCmd->add_option("--height", clip.height, "Picture height, pixels (even)")
        ->capture_default_str()
        ->check(CLI::Range(240, 2160));
    clipCmd->add_option("--fps", clip.framesPerSecond, "Frames per second")
        ->capture_default_str()
        ->check(CLI::Range(1, 120));
    clipCmd->add_option("--layout", clip.layout, "grid (videos stacked beside the avatar) or row")
        ->capture_default_str()
        ->check(CLI::IsMember({"grid", "row"}));
    clipCmd->add_option("--view", clip.views, "A camera to show (front, side); default: all");
    auto* clipEstimator =
        clipCmd->add_option("--estimator", clip.estimator, "Orientation estimator for the avatar")
            ->capture_default_str();
    auto* clipRoot =
        clipCmd->add_option("--root", clip.root, "The avatar's root motion: fixed or feet")
            ->capture_default_str()
            ->check(CLI::IsMember({"fixed", "feet"}));
    auto* clipMounting =
        clipCmd
            ->add_option("--mounting", clip.mounting,
                         "Mounting corrections to use instead of processing/mounting.json")
            ->check(CLI::ExistingFile);
    auto* clipVideoSync =
        clipCmd
            ->add_option("--video-sync", clip.videoSync,
                         "Video offsets to use instead of processing/video-sync.json")
            ->check(CLI::ExistingFile);
    clipCmd
        ->add_option("--settings", clip.settings,
                     "Every processing choice in one file (docs/cli.md), instead of "
                     "--estimator, --root, --mounting and --video-sync")
        ->check(CLI::ExistingFile)
        ->excludes(clipEstimator)
        ->excludes(clipRoot)
        ->excludes(clipMounting)
        ->excludes(clipVideoSync);
    clipCmd->add_flag("--progress", clip.progress, "Print \"progress DONE TOTAL\" per frame");
    clipCmd->add_flag("--json", clip.json, "Print a JSON object");
#endif

    CLI11_PARSE(app, argc, argv);
    try {
        if (*inspectCmd) {
            return runInspect(inspect);
        }
        if (*calibrateCmd) {
            return runCalibrate(calibrate);
        }
        if (*driftCmd) {
            return runDrift(drift);
        }
        if (*syncCmd) {
            return runSync(sync);
        }
        if (*nearFallsCmd) {
            return runNearFalls(nearFalls);
        }
        if (*annotationsCmd) {
            return runAnnotations(annotations);
        }
        if (*broadCmd) {
            return runBenchmarkBroad(broad);
        }
        if (*sessionsCmd) {
            return runBenchmarkSessions(sessions);
        }
        if (*evaluateCmd) {
            return runEvaluate(evaluate);
        }
        if (*simulateCmd) {
            return runSimulate(simulate);
        }
        if (*driftSimCmd) {
            return runSimulateDrift(simulateDrift);
        }
#ifdef INERTIALAB_HAVE_LAB_SCENE
        if (*renderCmd) {
            if ((render.width % 2) != 0 || (render.height % 2) != 0) {
                throw inertialab::Error("--width and --height must be even (H.264's 4:2:0).");
            }
            render.front = !onlySide;
            render.side = !onlyFront;
            return runRenderVideo(render);
        }
        if (*clipCmd) {
            if (clip.annotation.empty() && clip.range.empty() && clip.tier.empty()) {
                throw inertialab::Error(
                    "export-clip needs --annotation ID, --range A:B or --tier NAME.");
            }
            return runExportClip(clip);
        }
#endif
    } catch (const inertialab::Error& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    } catch (...) {
        std::cerr << "error: an unexpected failure stopped inertialab-cli.\n";
        return 1;
    }
}
