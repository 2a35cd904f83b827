#pragma once

#include "core/calibration/NodeCalibration.h"
#include "core/io/CalibratedStream.h"
#include "core/io/NodeRecording.h"

namespace inertialab {

/// Applies a node's calibration to its raw counts (eqs 5.1, 5.2): acceleration in m/s^2,
/// angular rate in rad/s, time in ns from the unwrapped 16-bit counter.
class StreamCalibrator {
public:
    static CalibratedStream apply(const RawStream& raw, const NodeCalibration& calibration);
    /// Raw recordings are calibrated; recordings already in physical units are returned as is.
    static CalibratedStream apply(const NodeRecording& recording,
                                  const NodeCalibration& calibration);
};

} // namespace inertialab
