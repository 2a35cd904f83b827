#pragma once

#include "core/calibration/NodeCalibration.h"
#include "core/calibration/StaticWindowFinder.h"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

struct CalibrationParams {
    StaticWindowParams still;
    double gyroCountsPerDegS = NodeCalibration::kFactoryGyroCountsPerDegS; ///< eq 5.2 default
    double minAccelSpanCounts = 100.0; ///< counts; a real +1 g / -1 g span is ~526 counts
    double maxCrossAxisG = 0.25;       ///< g; other axes' reading allowed in an axis's pose
};

/// What calibration found, for the CLI's table and the GUI.
struct CalibrationResult {
    NodeCalibration calibration;
    std::vector<StaticWindow> windows;
    std::array<std::size_t, 3> plusWindow{}; ///< index into windows, per accelerometer axis
    std::array<std::size_t, 3> minusWindow{};
    std::vector<std::string> warnings;
};

/// Thesis 5.1 from one calibration recording: the node lies still in poses with each axis up and
/// down (~20 s each). Still windows are found automatically; per accelerometer axis the window
/// with the highest reading is its +1 g pose and the lowest its -1 g pose (eq 5.1); the gyroscope
/// zero level is the mean over all still windows (eq 5.2 with the measured zero level).
class CalibrationEstimator {
public:
    CalibrationEstimator(double rateHz, CalibrationParams params = {});
    /// Throws CalibrationError naming `file` when a pose is missing.
    CalibrationResult estimate(const RawStream& raw, const std::filesystem::path& file) const;

private:
    double rateHz_;
    CalibrationParams params_;
};

} // namespace inertialab
