#pragma once

#include "core/io/CalibratedStream.h"

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>

namespace inertialab {

struct ZeroErrorParams {
    double windowS = 5.0;       ///< s, the protocol's zero-error window (thesis 6.1.3): quiet
                                ///< time wanted; less is used with a wider uncertainty
    double marginS = 0.5;       ///< s left out before the motion onset
    double quietStdDegS = 4.0;  ///< deg/s; a second whose rate spreads more (per axis) is
                                ///< movement. People standing still sway: 1-1.6 deg/s at the
                                ///< sternum, plus 0.3 deg/s of gyro noise (docs/synchronization.md)
    double quietMeanDegS = 4.0; ///< deg/s; and its mean rate stays this close to the
                                ///< recording's median (no steady turn)
    double quietAccStdMS2 = 0.5;   ///< m/s^2; and its acceleration spreads less than this per axis
                                   ///< (sway: ~0.05; walking: 1-3). Not |a| against 1 g: factory
                                   ///< calibrations read a lying node's 1 g as 1.2 g
    double swayCorrelationS = 0.5; ///< s over which sway's errors are alike (uncertainty)
    double warnAboveDegS = 0.1;    ///< deg/s of uncertainty that earns a warning
};

/// Thesis 6.1.3 and Table 6.1 for one node, made to hold for people who sway: the zero error
/// is the gyro rate that the node's own tilt, seen by gravity in its accelerometer, does not
/// explain, over quiet time (seconds without movement, sway allowed). The protocol's window
/// before the first motion comes first, extended back over all the quiet before it; when that
/// is shorter than `windowS`, quiet stretches after the motion are added, nearest first. Each
/// stretch gives the slope of (integrated gyro - tilt from gravity): sway moves both alike and
/// cancels, a constant zero error remains. The stretches are averaged by their uncertainty.
/// `before` is the plain mean rate over the main window (Table 6.1's "before"); `after` is the
/// mean of the compensated rate over a quiet stretch not used for the estimate, so it measures
/// what compensation achieves rather than being zero by construction.
struct ZeroErrorReport {
    std::size_t windowBegin = 0; ///< samples [begin, end) of the main quiet stretch used
    std::size_t windowEnd = 0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero(); ///< rad/s, subtracted
    Eigen::Vector3d before = Eigen::Vector3d::Zero(); ///< rad/s
    Eigen::Vector3d after = Eigen::Vector3d::Zero();  ///< rad/s
    std::size_t checkBegin = 0;                       ///< where `after` was measured
    std::size_t checkEnd = 0;
    double quietS = 0.0;          ///< s of quiet time the offset comes from
    double uncertaintyDegS = 0.0; ///< 1 sigma, the largest of the three axes
    bool measured = true;         ///< false: no quiet second at all; the median rate is used
    std::string note;             ///< a sentence when the estimate is weak, else empty

    /// Never throws for a recording with samples: without a quiet second anywhere, the offset
    /// is the recording's median rate, `measured` is false and `note` says so.
    static ZeroErrorReport measure(const CalibratedStream& stream, std::size_t motionOnset,
                                   double rateHz, const ZeroErrorParams& params = {});
    /// The stream with `offset` subtracted from every gyro sample.
    CalibratedStream apply(const CalibratedStream& stream) const;
    /// The median gyro rate of each axis over the whole stream, rad/s: the resting rate of a
    /// recording that rests at least half the time.
    static Eigen::Vector3d medianRate(const CalibratedStream& stream);
};

} // namespace inertialab
