#pragma once

#include "core/io/CalibratedStream.h"

#include <Eigen/Core>
#include <cstddef>
#include <optional>

namespace inertialab {

struct ZeroErrorParams {
    double windowS = 5.0;    ///< s, the protocol's zero-error window (thesis 6.1.3)
    double marginS = 0.5;    ///< s left out before the motion onset
    double maxStdDegS = 0.6; ///< deg/s; a window whose rate spread is larger was not still
                             ///< (still noise is ~0.3 deg/s per axis)
};

/// Thesis 6.1.3 and Table 6.1 for one node: the mean gyro rate over the still window before the
/// first motion (the protocol's 5 s, extended back over all the stillness before it) is the zero
/// error, subtracted per axis. `before` is that mean; `after` is the
/// mean of the compensated rate over a second still stretch (the rest after the first
/// repetition when found, else the window's second half with the offset taken from the first),
/// so it measures what compensation achieves rather than being zero by construction.
struct ZeroErrorReport {
    std::size_t windowBegin = 0; ///< samples [begin, end) used
    std::size_t windowEnd = 0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< rad/s, subtracted
    Eigen::Vector3d before = Eigen::Vector3d::Zero(); ///< rad/s
    Eigen::Vector3d after = Eigen::Vector3d::Zero();  ///< rad/s
    std::size_t checkBegin = 0;                       ///< where `after` was measured
    std::size_t checkEnd = 0;

    /// Finds the window before `motionOnset` (samples; the longest still stretch before it when
    /// the protocol window is not still) and the check stretch. Throws Error when there is no
    /// still stretch of at least 1 s before the motion.
    static ZeroErrorReport measure(const CalibratedStream& stream, std::size_t motionOnset,
                                   double rateHz, const ZeroErrorParams& params = {});
    /// The stream with `offset` subtracted from every gyro sample.
    CalibratedStream apply(const CalibratedStream& stream) const;
};

} // namespace inertialab
