#pragma once

#include "core/orientation/GravityFilter.h"
#include "core/orientation/OrientationEstimator.h"

namespace inertialab {

/// Parameters of the `smoother` estimator (docs/algorithms.md). Times in seconds.
struct RecordingSmootherParams {
    GravityFilterParams forward; ///< the causal pass that finds the rests
    double restEndTrimS = 0.5;   ///< dropped from the end of each rest (the detector's lag)
    double tauAccS = 4.0; ///< zero-phase (forwards and backwards) Butterworth low-pass of the
                          ///< inertial-frame accelerometer
    bool coningCorrection = true; ///< add the two-sample coning term to each increment
};

/// `smoother`: for recorded sessions. Uses the whole recording: the gyroscope bias is measured
/// in every rest and interpolated between them, and the accelerometer in the almost-inertial
/// frame is low-passed forwards and backwards (zero phase, so the correction does not lag).
/// update() alone is the causal `filter` (a live stream has no future); track() is the
/// smoother.
class RecordingSmoother : public OrientationEstimator {
public:
    explicit RecordingSmoother(double periodS, RecordingSmootherParams params = {});
    std::string id() const override { return "smoother"; }
    void reset(const Eigen::Quaterniond& initial) override { forward_.reset(initial); }
    void update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc) override
    {
        forward_.update(gyr, acc);
    }
    Eigen::Quaterniond orientation() const override { return forward_.orientation(); }
    std::vector<Eigen::Quaterniond> track(const std::vector<Eigen::Vector3d>& gyr,
                                          const std::vector<Eigen::Vector3d>& acc,
                                          const Eigen::Quaterniond& initial) override;

private:
    /// 1 where the forward filter saw rest, widened back over the rest detector's delay and
    /// trimmed at the end by restEndTrimS.
    std::vector<char> findRests(const std::vector<Eigen::Vector3d>& gyr,
                                const std::vector<Eigen::Vector3d>& acc,
                                const Eigen::Quaterniond& initial);
    /// The mean gyroscope reading of every rest, linearly interpolated between their centres.
    /// Without any rest, the forward filter's final bias throughout.
    std::vector<Eigen::Vector3d> restBias(const std::vector<Eigen::Vector3d>& gyr,
                                          const std::vector<char>& rest) const;
    /// Strapdown with the bias removed, then every sample's inclination corrected towards the
    /// zero-phase low-passed inertial-frame accelerometer. Writes into q.
    void integrateAndCorrect(const std::vector<Eigen::Vector3d>& gyr,
                             const std::vector<Eigen::Vector3d>& acc,
                             const std::vector<Eigen::Vector3d>& bias,
                             const Eigen::Quaterniond& initial,
                             std::vector<Eigen::Quaterniond>& q) const;

    RecordingSmootherParams params_;
    double periodS_;
    GravityFilter forward_;
    Eigen::Vector3d forwardBias_ = Eigen::Vector3d::Zero(); ///< at the end of findRests()
};

} // namespace inertialab
