#pragma once

#include "core/calibration/NodeCalibration.h"
#include "core/io/RawStream.h"

#include <array>
#include <filesystem>

namespace inertialab {

/// Table 5.1 for one channel of a long static recording.
struct ChannelDrift {
    double beginMeanCounts = 0.0;      ///< mean of the first window
    double endMeanCounts = 0.0;        ///< mean of the last window
    double rawError = 0.0;             ///< begin - end, counts (the thesis's sign)
    double physicalError = 0.0;        ///< rawError in g (accelerometer) or deg/s (gyroscope)
    double slopeCountsPerHour = 0.0;   ///< least-squares line through every sample
    double slopePhysicalPerHour = 0.0; ///< g/h or deg/s/h
    double sensitivity = 0.0;          ///< g per count or deg/s per count used above
};

struct DriftParams {
    double windowS = 60.0; ///< s, length of the first and last windows compared
};

/// The overnight drift test of thesis 5.2 (Table 5.1) for all six channels.
struct DriftReport {
    std::array<ChannelDrift, 6> channels;
    double durationS = 0.0;
    double windowS = 0.0;
    std::size_t samples = 0;

    /// Throws CalibrationError naming `file` when the recording is shorter than two windows.
    static DriftReport analyse(const RawStream& raw, const NodeCalibration& calibration,
                               double rateHz, const DriftParams& params,
                               const std::filesystem::path& file);
};

} // namespace inertialab
