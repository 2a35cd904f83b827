#include "app/cli/Commands.h"
#include "app/cli/PositiveNumber.h"
#include "app/cli/TextTable.h"
#include "core/Error.h"
#include "core/calibration/CalibrationEstimator.h"
#include "core/io/ReaderRegistry.h"
#include "core/session/OutputCheck.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace inertialab::cli {

int runCalibrate(const CalibrateOptions& options)
{
    OutputCheck::refuse(options.output, {options.recording});
    const NodeRecording recording = ReaderRegistry::instance().read(options.recording);
    if (!recording.raw) {
        throw CalibrationError(
            "this recording is already in physical units (" + recording.format +
                "); calibration needs raw ADC counts as a SHIMMER node logs them.",
            options.recording);
    }
    CalibrationParams params;
    params.still.minDurationS = options.minStillS;
    const CalibrationResult result =
        CalibrationEstimator(options.rateHz, params).estimate(*recording.raw, options.recording);
    result.calibration.save(options.output);

    if (options.json) {
        nlohmann::json windows = nlohmann::json::array();
        for (const StaticWindow& w : result.windows) {
            windows.push_back(
                {{"begin_sample", w.begin}, {"end_sample", w.end}, {"mean_counts", w.mean}});
        }
        nlohmann::json out = {{"output", options.output.generic_string()},
                              {"calibration", result.calibration.toJson()},
                              {"still_windows", windows},
                              {"warnings", result.warnings}};
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    const NodeCalibration& c = result.calibration;
    std::cout << "Found " << result.windows.size() << " still poses in "
              << options.recording.generic_string() << ".\n\n";
    TextTable accel({"accel axis", "+1 g counts", "-1 g counts", "midpoint", "g per count",
                     "+1 g pose samples", "-1 g pose samples"});
    constexpr const char* kAxis[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        const StaticWindow& plus = result.windows[result.plusWindow[a]];
        const StaticWindow& minus = result.windows[result.minusWindow[a]];
        accel.addRow({kAxis[a], TextTable::number(c.accelPlus1g[a], 2),
                      TextTable::number(c.accelMinus1g[a], 2),
                      TextTable::number(c.accelMidpoint(a), 2),
                      TextTable::number(c.accelGPerCount(a), 6),
                      std::to_string(plus.begin) + "-" + std::to_string(plus.end),
                      std::to_string(minus.begin) + "-" + std::to_string(minus.end)});
    }
    accel.print(std::cout);
    std::cout << '\n';
    TextTable gyro({"gyro axis", "zero level counts", "counts per deg/s"});
    for (int a = 0; a < 3; ++a) {
        gyro.addRow({kAxis[a], TextTable::number(c.gyroZero[a], 2),
                     TextTable::number(c.gyroCountsPerDegS[a], 3)});
    }
    gyro.print(std::cout);
    for (const std::string& w : result.warnings) {
        std::cout << "warning: " << w << '\n';
    }
    std::cout << "\nWrote " << options.output.generic_string() << '\n';
    return 0;
}

void addCalibrateCommand(CLI::App& app, Runner& selected)
{
    auto calibrate = std::make_shared<CalibrateOptions>();
    auto* calibrateCmd = app.add_subcommand(
        "calibrate", "Derive a node's calibration (thesis 5.1) from a recording of still poses");
    calibrateCmd->add_option("RECORDING", calibrate->recording, "Raw node file")->required();
    calibrateCmd->add_option("-o,--output", calibrate->output, "Calibration file to write")
        ->required();
    calibrateCmd->add_option("--rate", calibrate->rateHz, "Sampling rate, Hz")
        ->capture_default_str()
        ->check(positiveNumber());
    calibrateCmd->add_option("--min-still", calibrate->minStillS, "Shortest still pose, s")
        ->capture_default_str()
        ->check(positiveNumber());
    calibrateCmd->add_flag("--json", calibrate->json, "Print a JSON object (docs/cli.md)");
    calibrateCmd->callback(
        [calibrate, &selected] { selected = [calibrate] { return runCalibrate(*calibrate); }; });
}

} // namespace inertialab::cli
