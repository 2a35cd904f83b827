#include "app/cli/Commands.h"
#include "app/cli/PositiveNumber.h"
#include "app/cli/TextTable.h"
#include "core/Error.h"
#include "core/analysis/DriftAnalysis.h"
#include "core/io/ReaderRegistry.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace inertialab::cli {

int runDrift(const DriftOptions& options)
{
    const NodeRecording recording = ReaderRegistry::instance().read(options.recording);
    if (!recording.raw) {
        throw CalibrationError("this recording is already in physical units (" + recording.format +
                                   "); the drift test works on raw ADC counts.",
                               options.recording);
    }
    const NodeCalibration calibration = options.calibration
                                            ? NodeCalibration::load(*options.calibration)
                                            : NodeCalibration::factory();
    DriftParams params;
    params.windowS = options.windowS;
    const DriftReport report = DriftReport::analyse(*recording.raw, calibration, options.rateHz,
                                                    params, options.recording);

    static constexpr const char* kNames[6] = {"accel_x", "accel_y", "accel_z",
                                              "gyro_x",  "gyro_y",  "gyro_z"};
    if (options.json) {
        nlohmann::json channels = nlohmann::json::array();
        for (std::size_t c = 0; c < 6; ++c) {
            const ChannelDrift& d = report.channels[c];
            const char* unit = c < 3 ? "g" : "deg/s";
            channels.push_back({{"channel", kNames[c]},
                                {"unit", unit},
                                {"sensitivity_per_count", d.sensitivity},
                                {"begin_mean_counts", d.beginMeanCounts},
                                {"end_mean_counts", d.endMeanCounts},
                                {"raw_error_counts", d.rawError},
                                {"physical_error", d.physicalError},
                                {"slope_counts_per_hour", d.slopeCountsPerHour},
                                {"slope_physical_per_hour", d.slopePhysicalPerHour}});
        }
        const nlohmann::json out = {{"recording", options.recording.generic_string()},
                                    {"samples", report.samples},
                                    {"duration_s", report.durationS},
                                    {"window_s", report.windowS},
                                    {"calibration", calibration.source},
                                    {"channels", channels}};
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    std::cout << "Drift test of " << options.recording.generic_string() << ": " << report.samples
              << " samples, " << TextTable::number(report.durationS / 3600.0, 2)
              << " h; first and last " << report.windowS << " s compared (thesis Table 5.1).\n"
              << "Sensitivity from " << calibration.source << ".\n\n";
    TextTable table({"channel", "sensitivity", "begin mean", "end mean", "error raw", "error real",
                     "slope counts/h", "slope real/h"});
    for (std::size_t c = 0; c < 6; ++c) {
        const ChannelDrift& d = report.channels[c];
        const std::string unit = c < 3 ? " g" : " deg/s";
        table.addRow({kNames[c], TextTable::number(d.sensitivity, 4) + unit,
                      TextTable::number(d.beginMeanCounts, 4),
                      TextTable::number(d.endMeanCounts, 4), TextTable::number(d.rawError, 4),
                      TextTable::number(d.physicalError, 4) + unit,
                      TextTable::number(d.slopeCountsPerHour, 4),
                      TextTable::number(d.slopePhysicalPerHour, 5) + unit});
    }
    table.print(std::cout);
    return 0;
}

void addDriftCommand(CLI::App& app, Runner& selected)
{
    auto drift = std::make_shared<DriftOptions>();
    auto* driftCmd = app.add_subcommand(
        "drift", "Analyse a long static recording for drift (thesis 5.2, Table 5.1)");
    driftCmd->add_option("RECORDING", drift->recording, "Raw node file")->required();
    driftCmd->add_option("--calibration", drift->calibration,
                         "Node calibration file (default: factory sensitivities)");
    driftCmd->add_option("--rate", drift->rateHz, "Sampling rate, Hz")
        ->capture_default_str()
        ->check(positiveNumber());
    driftCmd->add_option("--window", drift->windowS, "First/last window compared, s")
        ->capture_default_str()
        ->check(positiveNumber());
    driftCmd->add_flag("--json", drift->json, "Print a JSON object (docs/cli.md)");
    driftCmd->callback([drift, &selected] { selected = [drift] { return runDrift(*drift); }; });
}

} // namespace inertialab::cli
