#include "app/cli/Commands.h"
#include "core/Error.h"
#include "core/export/CsvExport.h"
#include "core/export/OpenSimExport.h"
#include "core/io/AtomicFile.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/pipeline/ProcessingSettings.h"
#include "core/pipeline/ProcessingVersion.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>

namespace inertialab::cli {
namespace {

/// "A:B" in seconds.
std::pair<double, double> rangeOf(const std::string& text)
{
    const std::size_t colon = text.find(':');
    try {
        if (colon != std::string::npos) {
            std::size_t usedA = 0;
            std::size_t usedB = 0;
            const std::string a = text.substr(0, colon);
            const std::string b = text.substr(colon + 1);
            const double begin = std::stod(a, &usedA);
            const double end = std::stod(b, &usedB);
            if (usedA == a.size() && usedB == b.size()) {
                return {begin, end};
            }
        }
    } catch (const std::logic_error&) {
    }
    throw Error("--range takes two times in seconds from the session's start, as 12.5:40; got '" +
                text + "'.");
}

} // namespace

int runExport(const ExportOptions& options)
{
    const auto what = exportWhatFromKey(options.what);
    if (!what) {
        throw Error("--what takes signals, orientations, joint-angles or positions; got '" +
                    options.what + "'.");
    }
    const bool opensim = options.format == "opensim";
    if (opensim && *what != ExportWhat::Orientations) {
        throw Error("--format opensim writes the orientations (OpenSense's IMU orientation "
                    "table) so far; export " +
                    options.what + " as csv.");
    }
    ProcessingSettings settings = ProcessingSettings::ofSession(options.session);
    if (options.estimator) {
        EstimatorRegistry::create(*options.estimator, 0.02); // an unknown id fails here
        settings.estimator = *options.estimator;
    }
    if (options.root) {
        settings.root = *options.root == "feet" ? RootMotion::FootContact : RootMotion::FixedHip;
    }
    CsvExportOptions csv;
    csv.what = *what;
    if (options.range) {
        csv.rangeS = rangeOf(*options.range);
    }
    const ProcessedSession session = ProcessedSession::open(options.session, settings.syncParams());
    for (const std::string& w : session.warnings) {
        std::cerr << "warning: " << w << '\n';
    }
    std::shared_ptr<const SessionPose> pose;
    csv.provenance = {"InertiaLab " + std::string(processingVersion()) + ": " +
                          std::string(toKey(*what)) + " of " + options.session.generic_string(),
                      "written " + utcNowIso8601(),
                      "time_s: seconds from the session's start, on its synchronized time base"};
    if (*what != ExportWhat::Signals) {
        pose = session.pose(settings.poseOptions());
        csv.provenance.push_back(
            "estimator " + settings.estimator + "; hip " +
            (settings.root == RootMotion::FootContact ? "foot contact" : "fixed") + "; mounts " +
            (settings.estimateMounting ? "calibrated from standing" : "nominal") +
            "; hinge heading " + (settings.hingeHeading ? "on" : "off") + "; " +
            std::to_string(settings.corrections.size()) + " mounting correction(s)");
        csv.provenance.emplace_back(
            "earth frame x forward at the start, y left, z up; docs/body.md");
    } else {
        csv.provenance.emplace_back("node frames; calibrated, synchronized, zero error removed");
    }
    const std::string text = opensim ? OpenSimExport::imuOrientations(session, *pose, csv.rangeS)
                                     : CsvExport::text(session, pose.get(), csv);
    AtomicFile::write(options.output, text);
    const std::size_t headerLines = opensim ? 6 : csv.provenance.size() + 1;
    std::cout << "Wrote " << options.output.generic_string() << " ("
              << static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) - headerLines
              << " rows of " << toKey(*what) << ")\n";
    return 0;
}

void addExportCommand(CLI::App& app, Runner& selected)
{
    auto options = std::make_shared<ExportOptions>();
    auto* cmd = app.add_subcommand(
        "export", "A session's signals, orientations, joint angles or positions as a CSV table");
    cmd->add_option("SESSION", options->session, "Session folder")->required();
    cmd->add_option("--what", options->what,
                    "signals, orientations, joint-angles or positions (docs/exports.md)")
        ->required();
    cmd->add_option("--format", options->format,
                    "csv, or opensim (orientations as OpenSense's IMU orientation table)")
        ->default_val("csv")
        ->check(CLI::IsMember({"csv", "opensim"}));
    cmd->add_option("-o,--output", options->output, "The file to write")->required();
    cmd->add_option("--estimator", options->estimator,
                    "Orientation estimator id (default: the session's saved choice)");
    cmd->add_option("--root", options->root, "Hip motion: fixed or feet")
        ->check(CLI::IsMember({"fixed", "feet"}));
    cmd->add_option("--range", options->range, "A:B, seconds from the session's start");
    cmd->callback([options, &selected] { selected = [options] { return runExport(*options); }; });
}

} // namespace inertialab::cli
