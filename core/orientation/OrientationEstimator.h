#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace inertialab {

/// What every orientation estimator is (ARCHITECTURE.md): constructed with its sampling
/// period, reset to an initial orientation, then fed one sample at a time. Orientations are unit
/// quaternions (w, x, y, z) rotating node-frame vectors into the earth frame (z up, heading
/// arbitrary). update() allocates nothing.
class OrientationEstimator {
public:
    virtual ~OrientationEstimator() = default;

    /// The registry id: "exact", "single", "optimal", "filter", "smoother".
    virtual std::string id() const = 0;
    virtual void reset(const Eigen::Quaterniond& initial) = 0;
    /// One sample: angular rate in rad/s and specific force in m/s^2, node frame.
    virtual void update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc) = 0;
    virtual Eigen::Quaterniond orientation() const = 0;

    /// A whole recording: reset to the initial orientation (InitialAttitude), then update on
    /// every sample. Throws FormatError with the sample index on NaN or Inf input. Estimators
    /// that look at the future (smoothers) override it.
    virtual std::vector<Eigen::Quaterniond> track(const std::vector<Eigen::Vector3d>& gyr,
                                                  const std::vector<Eigen::Vector3d>& acc,
                                                  const Eigen::Quaterniond& initial);

protected:
    /// Throws Error when the two differ in length.
    static void requireSameLength(const std::vector<Eigen::Vector3d>& gyr,
                                  const std::vector<Eigen::Vector3d>& acc);
    /// Throws FormatError naming the sample when either value is NaN or Inf.
    static void requireFinite(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc,
                              std::size_t sample);
};

} // namespace inertialab
