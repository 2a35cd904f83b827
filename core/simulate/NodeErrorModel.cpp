#include "core/simulate/NodeErrorModel.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace inertialab {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Rows are the sensor's actual axes in node coordinates: the nominal ones tilted by small
/// random angles (non-orthogonal, as real sensor packages are).
Eigen::Matrix3d misaligned(double sigmaDeg, std::mt19937_64& rng)
{
    std::normal_distribution<double> angle(0.0, sigmaDeg / kDegPerRad);
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
            if (r != c) {
                m(r, c) = std::sin(angle(rng));
            }
        }
        m.row(r).normalize();
    }
    return m;
}

std::uint16_t toAdc(double counts)
{
    return static_cast<std::uint16_t>(std::clamp(std::round(counts), 0.0, 4095.0));
}

} // namespace

NodeErrorModel NodeErrorModel::draw(const NodeErrorParams& p, std::mt19937_64& rng)
{
    NodeErrorModel m;
    m.params = p;
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int a = 0; a < 3; ++a) {
        m.accelZero[a] = p.accelZeroMean + p.accelZeroSigma * unit(rng);
        m.accelGPerCount[a] = p.accelGPerCount * (1.0 + p.accelSensitivitySigma * unit(rng));
        m.gyroZero[a] = p.gyroZeroMean + p.gyroZeroSigma * unit(rng);
        m.gyroCountsPerDegS[a] = p.gyroCountsPerDegS * (1.0 + p.gyroScaleSigma * unit(rng));
    }
    m.accelAxes = misaligned(p.misalignmentDeg, rng);
    m.gyroAxes = misaligned(p.misalignmentDeg, rng);
    m.powerOn(rng);
    return m;
}

NodeErrorModel NodeErrorModel::ideal()
{
    NodeErrorModel m;
    m.params = NodeErrorParams{};
    m.params.accelZeroWalk = 0.0;
    m.params.gyroBiasWalk = 0.0;
    m.params.gyroTurnOnBiasDegS = 0.0;
    for (int a = 0; a < 3; ++a) {
        m.accelZero[a] = m.params.accelZeroMean;
        m.accelGPerCount[a] = m.params.accelGPerCount;
        m.gyroZero[a] = m.params.gyroZeroMean;
        m.gyroCountsPerDegS[a] = m.params.gyroCountsPerDegS;
    }
    m.noise = false;
    return m;
}

void NodeErrorModel::powerOn(std::mt19937_64& rng)
{
    std::normal_distribution<double> unit(0.0, 1.0);
    for (int a = 0; a < 3; ++a) {
        turnOnBiasDegS_[a] = params.gyroTurnOnBiasDegS * unit(rng);
    }
    gyroWalkDegS_.setZero();
    accelWalkG_.setZero();
}

Eigen::Vector3d NodeErrorModel::gyroBiasRadS() const
{
    return (turnOnBiasDegS_ + gyroWalkDegS_) / kDegPerRad;
}

AdcSample NodeErrorModel::measure(const IdealSample& ideal, double dtS, std::mt19937_64& rng)
{
    std::normal_distribution<double> unit(0.0, 1.0);
    const double sqrtDt = std::sqrt(dtS);
    for (int a = 0; a < 3; ++a) {
        gyroWalkDegS_[a] += params.gyroBiasWalk * sqrtDt * unit(rng);
        accelWalkG_[a] += params.accelZeroWalk * sqrtDt * unit(rng);
    }
    const Eigen::Vector3d accG = accelAxes * ideal.specificForce / 9.80665 + accelWalkG_;
    const Eigen::Vector3d gyrDegS =
        gyroAxes * ideal.angularRate * kDegPerRad + turnOnBiasDegS_ + gyroWalkDegS_;
    AdcSample s{};
    for (int a = 0; a < 3; ++a) {
        const double accNoise = noise ? params.accelNoiseCounts * unit(rng) : 0.0;
        const double gyrNoise = noise ? params.gyroNoiseCounts * unit(rng) : 0.0;
        s[static_cast<std::size_t>(a)] =
            toAdc(accelZero[a] + accG[a] / accelGPerCount[a] + accNoise);
        s[3 + static_cast<std::size_t>(a)] =
            toAdc(gyroZero[a] + gyrDegS[a] * gyroCountsPerDegS[a] + gyrNoise);
    }
    return s;
}

nlohmann::json NodeErrorModel::toJson() const
{
    auto matrix = [](const Eigen::Matrix3d& m) {
        nlohmann::json rows = nlohmann::json::array();
        for (int r = 0; r < 3; ++r) {
            rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
        }
        return rows;
    };
    const Eigen::Vector3d bias = gyroBiasRadS();
    return {{"accel_zero_counts", accelZero},
            {"accel_g_per_count", accelGPerCount},
            {"accel_axes", matrix(accelAxes)},
            {"accel_noise_counts", noise ? params.accelNoiseCounts : 0.0},
            {"gyro_zero_counts", gyroZero},
            {"gyro_counts_per_deg_s", gyroCountsPerDegS},
            {"gyro_axes", matrix(gyroAxes)},
            {"gyro_noise_counts", noise ? params.gyroNoiseCounts : 0.0},
            {"gyro_offset_now_rad_s", {bias.x(), bias.y(), bias.z()}},
            {"gyro_bias_walk_deg_s_per_sqrt_s", params.gyroBiasWalk},
            {"accel_zero_walk_g_per_sqrt_s", params.accelZeroWalk}};
}

} // namespace inertialab
