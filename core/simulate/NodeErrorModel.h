#pragma once

#include "core/io/RawStream.h"
#include "core/simulate/IdealSample.h"

#include <Eigen/Core>
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <random>

namespace inertialab {

/// The spread of real SHIMMER units, from which each simulated node draws its own errors.
/// Defaults follow the thesis (5.1, Tables 5.1 and 6.1) and the MMA7361 / gyroscope datasheet
/// orders of magnitude; docs/simulator.md gives the reasoning for each.
struct NodeErrorParams {
    double accelZeroMean = 2048.0;       ///< counts
    double accelZeroSigma = 12.0;        ///< counts, unit to unit
    double accelGPerCount = 0.0038;      ///< g per count (thesis 5.1)
    double accelSensitivitySigma = 0.03; ///< relative, unit to unit and axis to axis
    double accelNoiseCounts = 1.0;       ///< white noise, counts (about 3.7 mg)
    double accelZeroWalk = 2e-5;         ///< g per sqrt(s): Table 5.1's 0.005 g over 16 h
    double gyroZeroMean = 1843.0;        ///< counts (eq 5.2's factory value)
    double gyroZeroSigma = 6.0;          ///< counts (Table 5.1 measured 1836)
    double gyroCountsPerDegS = 2.731;    ///< counts per deg/s (eq 5.2)
    double gyroScaleSigma = 0.01;        ///< relative scale error, not removed by calibration
    double gyroNoiseCounts = 0.8;        ///< white noise, counts (about 0.3 deg/s)
    double gyroTurnOnBiasDegS = 0.15;    ///< deg/s, sigma of the offset from the calibrated zero
                                         ///< at power-on (Table 6.1: 0.03 - 0.26 deg/s)
    double gyroBiasWalk = 5e-4;          ///< deg/s per sqrt(s): Table 5.1's 0.18 deg/s in 16 h
    double misalignmentDeg = 0.5;        ///< sigma of each off-axis angle, degrees
};

/// One unit's actual errors, drawn once, plus the state that evolves while it records (bias
/// random walks). Turns ideal readings into the 12-bit counts the node logs.
class NodeErrorModel {
public:
    static NodeErrorModel draw(const NodeErrorParams& params, std::mt19937_64& rng);

    /// A node with no errors but 12-bit quantisation and clipping at the factory levels.
    static NodeErrorModel ideal();

    /// Counts for one sample; `dtS` advances the random walks. Rounds and clips to 0..4095.
    AdcSample measure(const IdealSample& ideal, double dtS, std::mt19937_64& rng);

    /// The gyroscope offset from its calibrated zero right now, rad/s, node frame.
    Eigen::Vector3d gyroBiasRadS() const;
    /// Resets the evolving state to its power-on value (a new recording of the same unit), with a
    /// newly drawn turn-on bias.
    void powerOn(std::mt19937_64& rng);

    nlohmann::json toJson() const;

    // The unit's true characteristics (counts, per axis).
    std::array<double, 3> accelZero{};         ///< true 0 g level
    std::array<double, 3> accelGPerCount{};    ///< true sensitivity
    std::array<double, 3> gyroZero{};          ///< true zero level at calibration time
    std::array<double, 3> gyroCountsPerDegS{}; ///< true sensitivity (2.731 x (1 + scale error))
    Eigen::Matrix3d accelAxes = Eigen::Matrix3d::Identity(); ///< misalignment, sensor <- node
    Eigen::Matrix3d gyroAxes = Eigen::Matrix3d::Identity();
    NodeErrorParams params;
    bool noise = true;

private:
    Eigen::Vector3d turnOnBiasDegS_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d gyroWalkDegS_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d accelWalkG_ = Eigen::Vector3d::Zero();
};

} // namespace inertialab
