#pragma once

#include "core/video/ClipMargins.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace inertialab::cli {

/// How to run the subcommand the command line chose; set while parsing.
using Runner = std::function<int()>;

struct InspectOptions {
    std::filesystem::path session;
    bool json = false;
};

struct CalibrateOptions {
    std::filesystem::path recording;
    std::filesystem::path output;
    double rateHz = 50.0;
    double minStillS = 5.0;
    bool json = false;
};

struct DriftOptions {
    std::filesystem::path recording;
    std::optional<std::filesystem::path> calibration;
    double rateHz = 50.0;
    double windowS = 60.0;
    bool json = false;
};

struct SyncOptions {
    std::filesystem::path session;
    std::optional<std::string> reference; ///< location key
    bool noSave = false;
    bool json = false;
};

struct NearFallsOptions {
    std::filesystem::path session;
    double alphaFactor = 2.0;        ///< NearFallDetector::Params
    double alphaFloorDegS2 = 600.0;  ///< NearFallDetector::Params
    double baselinePercentile = 0.9; ///< NearFallDetector::Params
    bool json = false;
};

struct AnnotationsOptions {
    std::filesystem::path session;
    std::vector<std::string> propose; ///< "repetitions", "near-falls"
    std::vector<std::filesystem::path> imports;
    std::vector<std::filesystem::path> exports;
    bool noSave = false;
    bool json = false;
};

struct BenchmarkBroadOptions {
    std::vector<std::filesystem::path> files;
    double rateHz = 50.0;                ///< resampling target, Hz
    std::vector<std::string> estimators; ///< ids; empty: all
    bool json = false;
};

struct BenchmarkSessionsOptions {
    std::vector<std::filesystem::path> sessions; ///< folders with ground_truth/
    std::vector<std::string> estimators;         ///< ids; empty: all
    bool json = false;
};

struct ExportOptions {
    std::filesystem::path session;
    std::string what;   ///< signals, orientations, joint-angles, positions
    std::string format; ///< csv
    std::filesystem::path output;
    std::optional<std::string> estimator; ///< else the session's saved choice
    std::optional<std::string> root;      ///< fixed or feet; else the saved choice
    std::optional<std::string> range;     ///< "A:B", session seconds
};

struct EvaluateOptions {
    std::filesystem::path session;
    std::string estimator = "smoother";
    std::string root = "fixed";  ///< "fixed" (the thesis's fixed hip) or "feet" (foot contact)
    bool thesisMounting = false; ///< nominal straps, no standing calibration (thesis 6.3.2)
    bool noHingeHeading = false; ///< leave the headings across knees and elbows alone
    bool json = false;
};

struct SimulateOptions {
    std::string adl = "10"; ///< 1..10 or "all"
    int repetitions = 5;    ///< of ADLs 1-9
    std::uint64_t seed = 1;
    std::optional<std::filesystem::path> bvh;
    std::filesystem::path output;
    bool noiseless = false;
    bool noCalibration = false;
    double dropProbability = 0.0;
    double clockPpm = 0.0;
    int nearFalls = 0;
    int falls = 0;
    bool sway = false;
    bool realistic = false;
    double staggerS = -1.0; ///< < 0: as --realistic says
    std::string trial;      ///< "", near-fall, fall, adl, standing
    std::string kind;       ///< "", trip, slip, misstep, lateral
    std::string format = "shimmer";
    std::string locations = "thesis"; ///< thesis, lower-body or keys separated by commas
    double rateHz = 50.0;
    bool json = false;
};

struct NewSessionOptions {
    std::filesystem::path output;
    std::vector<std::string> nodes;                 ///< LOCATION=FILE[:SENSOR]
    std::vector<std::filesystem::path> sensorFiles; ///< every sensor at its label's location
    std::vector<std::string> calibrations;          ///< LOCATION=FILE
    std::vector<std::string> videos;                ///< VIEW=FILE
    std::vector<std::string> lengths;               ///< KEY=CM, as session.json names them
    std::filesystem::path csvLayout; ///< a CsvLayout (JSON) for every generic CSV node
    std::string subject;
    double heightCm = 0.0; ///< 0: no height given
    double rateHz = 0.0;   ///< 0: no rate given
    int adl = 0;           ///< 0: not one of the thesis's ADLs
    std::string description;
    bool link = false;
    bool copy = false;
    bool json = false;
};

struct SimulateDriftOptions {
    double hours = 16.0;
    std::uint64_t seed = 1;
    int nodes = 10;
    std::filesystem::path output;
};

struct RenderVideoOptions {
    std::filesystem::path session;
    bool front = true;
    bool side = true;
    int width = 1280;
    int height = 720;
    int framesPerSecond = 30;
    double frontOffsetS = -1.5; ///< session time of the front video's first frame, s
    double sideOffsetS = -0.9;  ///< the side camera starts a little later
    double tailS = 1.0;         ///< filmed after the recording ends, s
    double keyframeIntervalS = 2.0;
    int quality = 23; ///< x264 CRF
    bool json = false;
};

struct ExportClipOptions {
    std::filesystem::path session;
    std::string annotation; ///< an annotation's id, or
    std::string range;      ///< "A:B", seconds on the timeline
    std::string tier;       ///< or every annotation of a tier (output: a folder)
    /// An annotation's clip begins this long before it and ends this long after, s.
    double leadInS = ClipMargins::kDefaultLeadInS;
    double leadOutS = ClipMargins::kDefaultLeadOutS;
    std::filesystem::path output;
    int width = 1280;
    int height = 720;
    int framesPerSecond = 30;
    std::string layout = "grid";
    std::vector<std::string> views;
    std::string estimator = "smoother";
    std::string root = "fixed"; ///< root motion: fixed or feet
    /// Settings files to use instead of the session's saved ones (the workbench's unsaved
    /// mounting corrections and video offsets); empty: the session's.
    std::filesystem::path mounting;
    std::filesystem::path videoSync;
    /// Or every choice in one file (ProcessingSettings), instead of the four above.
    std::filesystem::path settings;
    bool progress = false; ///< "progress DONE TOTAL" lines on stdout, for the workbench
    bool json = false;
};

/// Each returns the process exit code; errors propagate as inertialab::Error.
int runInspect(const InspectOptions& options);
int runCalibrate(const CalibrateOptions& options);
int runDrift(const DriftOptions& options);
int runSimulate(const SimulateOptions& options);
int runSync(const SyncOptions& options);
int runNearFalls(const NearFallsOptions& options);
int runAnnotations(const AnnotationsOptions& options);
int runBenchmarkBroad(const BenchmarkBroadOptions& options);
int runBenchmarkSessions(const BenchmarkSessionsOptions& options);
int runEvaluate(const EvaluateOptions& options);
int runExport(const ExportOptions& options);
int runSimulateDrift(const SimulateDriftOptions& options);
int runNewSession(const NewSessionOptions& options);
/// Only in builds with the GUI (it renders with VTK).
int runRenderVideo(const RenderVideoOptions& options);
int runExportClip(const ExportClipOptions& options);

/// Each declares its subcommand and options on `app`; when the command line chooses it,
/// `selected` is set to run it (with the checks that need every option parsed).
void addInspectCommand(CLI::App& app, Runner& selected);
void addCalibrateCommand(CLI::App& app, Runner& selected);
void addDriftCommand(CLI::App& app, Runner& selected);
void addSimulateCommand(CLI::App& app, Runner& selected);
void addSimulateDriftCommand(CLI::App& app, Runner& selected);
void addNewSessionCommand(CLI::App& app, Runner& selected);
void addAnnotationsCommand(CLI::App& app, Runner& selected);
void addNearFallsCommand(CLI::App& app, Runner& selected);
void addSyncCommand(CLI::App& app, Runner& selected);
/// `benchmark broad` and `benchmark sessions`.
void addBenchmarkCommand(CLI::App& app, Runner& selected);
void addEvaluateCommand(CLI::App& app, Runner& selected);
void addExportCommand(CLI::App& app, Runner& selected);
void addRenderVideoCommand(CLI::App& app, Runner& selected);
void addExportClipCommand(CLI::App& app, Runner& selected);

} // namespace inertialab::cli
