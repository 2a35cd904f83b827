#pragma once

#include <filesystem>
#include <optional>

namespace inertialab::cli {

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

/// Each returns the process exit code; errors propagate as inertialab::Error.
int runInspect(const InspectOptions& options);
int runCalibrate(const CalibrateOptions& options);
int runDrift(const DriftOptions& options);

} // namespace inertialab::cli
