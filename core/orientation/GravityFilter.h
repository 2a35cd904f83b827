#pragma once

#include "core/orientation/ButterworthLowPass.h"
#include "core/orientation/OrientationEstimator.h"

namespace inertialab {

/// Parameters of the `filter` estimator (docs/algorithms.md). Times in seconds, rates in deg/s,
/// accelerations in m/s^2.
struct GravityFilterParams {
    double tauAccS = 5.0;         ///< low-pass of the accelerometer in the almost-inertial frame
    double restGyrDegS = 2.0;     ///< rest: low-passed |w - bias| below this ...
    double restAccMs2 = 0.5;      ///< ... and |a - low-passed a| below this ...
    double restMinS = 1.5;        ///< ... for at least this long
    double restFilterTauS = 0.5;  ///< low-pass used by the rest detector
    double biasTauRestS = 2.0;    ///< at rest the bias follows the low-passed gyro this fast
    double biasTauMotionS = 30.0; ///< in motion the inclination correction feeds the bias back
                                  ///< with this time constant (0: off); bias wanders over minutes
    double biasClipDegS = 2.0;    ///< the bias estimate never exceeds this per axis
    bool coningCorrection = true; ///< add the two-sample coning term to each increment
};

/// `filter`: a causal 6D estimator. The gyroscope is integrated (less the estimated bias) into
/// an almost-inertial frame; the accelerometer, rotated into that frame, is low-passed there
/// (linear accelerations of human motion average out, gravity does not) and the inclination is
/// corrected so the filtered vector points up; at rest the gyroscope bias is re-estimated.
/// Design after the principles in ORIENTATION-NOTES.md (Laidig & Seel 2023, Mahony et al.
/// 2008); own implementation.
class GravityFilter : public OrientationEstimator {
public:
    explicit GravityFilter(double periodS, GravityFilterParams params = {});
    std::string id() const override { return "filter"; }
    void reset(const Eigen::Quaterniond& initial) override;
    void update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc) override;
    Eigen::Quaterniond orientation() const override { return correction_ * strapdown_; }
    Eigen::Vector3d biasRadS() const { return bias_; }
    bool atRest() const { return restS_ >= params_.restMinS; }
    /// How long the node has been still so far, s (a multiple of the period).
    double stillS() const { return restS_; }

private:
    GravityFilterParams params_;
    double periodS_;
    Eigen::Quaterniond strapdown_ = Eigen::Quaterniond::Identity();  ///< node to inertial
    Eigen::Quaterniond correction_ = Eigen::Quaterniond::Identity(); ///< inertial to earth
    Eigen::Vector3d accInertial_ = Eigen::Vector3d::Zero();          ///< low-passed, m/s^2
    ButterworthLowPass<Eigen::Vector3d> accLowPass_; ///< of the inertial-frame accelerometer
    Eigen::Vector3d bias_ = Eigen::Vector3d::Zero(); ///< rad/s
    Eigen::Vector3d gyrLow_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d accLow_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d previousTheta_ = Eigen::Vector3d::Zero(); ///< last increment, rad
    double restS_ = 0.0;
    bool first_ = true;
};

} // namespace inertialab
