#include "core/orientation/GravityFilter.h"

#include "core/orientation/ExactIntegrator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inertialab {

GravityFilter::GravityFilter(double periodS, GravityFilterParams params)
    : params_(params)
    , periodS_(periodS)
    , accLowPass_(params.tauAccS, periodS)
{
}

void GravityFilter::reset(const Eigen::Quaterniond& initial)
{
    strapdown_ = initial.normalized();
    correction_ = Eigen::Quaterniond::Identity();
    accInertial_.setZero();
    bias_.setZero();
    gyrLow_.setZero();
    accLow_.setZero();
    restS_ = 0.0;
    previousTheta_.setZero();
    first_ = true;
}

void GravityFilter::update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc)
{
    constexpr double kRadPerDeg = std::numbers::pi / 180.0;
    // 1. Strapdown with the bias removed. The two-sample coning term (Miller 1983) is the
    // second-order part of the rotation over one period when the rate changes direction within
    // it; on BROAD's fast rotations at 47.6 Hz it takes the RMSE from 1.49 to 1.12 deg.
    const Eigen::Vector3d theta = (gyr - bias_) * periodS_;
    Eigen::Vector3d increment = theta;
    if (params_.coningCorrection && !first_) {
        increment += previousTheta_.cross(theta) / 12.0;
    }
    previousTheta_ = theta;
    strapdown_ = (strapdown_ * ExactIntegrator::exp(increment)).normalized();

    // 2. The accelerometer in the almost-inertial frame, low-passed there. A sample is the mean
    // over its period, so it is turned with the orientation half a period back.
    const Eigen::Vector3d aI = strapdown_ * (ExactIntegrator::exp(-0.5 * theta) * acc);
    if (first_) {
        // Start the low-pass at steady state on the first sample.
        accLowPass_.reset(aI);
        gyrLow_ = gyr;
        accLow_ = acc;
        first_ = false;
    }
    accInertial_ = accLowPass_.filter(aI);

    // 3. Inclination correction: turn the filtered vector, seen from earth, onto the vertical.
    const Eigen::Vector3d up = (correction_ * accInertial_).normalized();
    if (up.allFinite()) {
        const Eigen::Quaterniond turn =
            Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
        // In motion, a steady correction is the horizontal part of a bias the strapdown keeps
        // integrating: -(bias error) T per sample, in the body frame. Feed it back slowly
        // (an integral term, as in Mahony et al.'s complementary filter).
        if (params_.biasTauMotionS > 0.0 && restS_ < params_.restMinS) {
            const Eigen::AngleAxisd e(turn);
            const Eigen::Vector3d inBody = orientation().conjugate() * (e.axis() * e.angle());
            bias_ -= inBody / params_.biasTauMotionS;
            const double clip = params_.biasClipDegS * std::numbers::pi / 180.0;
            bias_ = bias_.cwiseMax(-clip).cwiseMin(clip);
        }
        correction_ = (turn * correction_).normalized();
    }

    // 4. Rest detection and bias: still for long enough, the low-passed gyro is the bias.
    const double kRest = std::min(1.0, periodS_ / params_.restFilterTauS);
    gyrLow_ += kRest * (gyr - gyrLow_);
    accLow_ += kRest * (acc - accLow_);
    const bool still = (gyrLow_ - bias_).norm() < params_.restGyrDegS * kRadPerDeg &&
                       (acc - accLow_).norm() < params_.restAccMs2;
    restS_ = still ? restS_ + periodS_ : 0.0;
    if (restS_ >= params_.restMinS) {
        bias_ += std::min(1.0, periodS_ / params_.biasTauRestS) * (gyrLow_ - bias_);
    }
}

} // namespace inertialab
