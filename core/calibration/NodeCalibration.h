#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace inertialab {

/// One node's calibration, in ADC counts, as the thesis records it (5.1):
/// accelerometer per axis the +1 g and -1 g readings (eq 5.1), gyroscope per axis the zero
/// level and the sensitivity in counts per deg/s (eq 5.2 with the measured zero level).
///
/// Sign convention: "+1 g" is the pose in which the axis reads +1 g of specific force, i.e. the
/// axis points up, away from the earth (the thesis names its poses by axis direction; see
/// docs/calibration.md).
struct NodeCalibration {
    static constexpr int kSchemaVersion = 1;
    static constexpr double kFactoryAccelZero = 2048.0;        ///< counts
    static constexpr double kFactoryAccelGPerCount = 0.0038;   ///< g per count (thesis 5.1)
    static constexpr double kFactoryGyroZero = 1843.0;         ///< counts (thesis eq 5.2)
    static constexpr double kFactoryGyroCountsPerDegS = 2.731; ///< counts per deg/s (eq 5.2)

    std::array<double, 3> accelPlus1g{};  ///< counts, axis up
    std::array<double, 3> accelMinus1g{}; ///< counts, axis down
    std::array<double, 3> gyroZero{};     ///< counts at rest
    std::array<double, 3> gyroCountsPerDegS{};
    std::string source;           ///< where the values came from, for people
    bool factoryDefaults = false; ///< true when no calibration recording was used

    static NodeCalibration factory();

    /// Midpoint m_n of eq 5.1, counts.
    double accelMidpoint(int axis) const { return 0.5 * (accelPlus1g[axis] + accelMinus1g[axis]); }
    /// Eq 5.1: value in g of an accelerometer reading on an axis.
    double accelG(int axis, double counts) const
    {
        return 2.0 * (counts - accelMidpoint(axis)) / (accelPlus1g[axis] - accelMinus1g[axis]);
    }
    /// g per count on an axis (the sensitivity Table 5.1 lists).
    double accelGPerCount(int axis) const { return 2.0 / (accelPlus1g[axis] - accelMinus1g[axis]); }
    /// Eq 5.2 with the measured zero level: angular rate in deg/s.
    double gyroDegS(int axis, double counts) const
    {
        return (counts - gyroZero[axis]) / gyroCountsPerDegS[axis];
    }

    nlohmann::json toJson() const;
    /// Throws CalibrationError naming `file` when a value is missing or unusable.
    static NodeCalibration fromJson(const nlohmann::json& json, const std::filesystem::path& file);
    static NodeCalibration load(const std::filesystem::path& file);
    /// Atomic save (AtomicFile).
    void save(const std::filesystem::path& file) const;
};

} // namespace inertialab
