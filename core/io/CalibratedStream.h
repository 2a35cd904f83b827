#pragma once

#include "core/Time.h"

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace inertialab {

/// One node's samples in physical units: time in ns from the recording's first sample,
/// specific force in m/s^2 and angular rate in rad/s, both in the node's frame.
struct CalibratedStream {
    std::vector<TimeNs> time;
    std::vector<Eigen::Vector3d> acc;
    std::vector<Eigen::Vector3d> gyr;

    std::size_t size() const { return time.size(); }
    void reserve(std::size_t n)
    {
        time.reserve(n);
        acc.reserve(n);
        gyr.reserve(n);
    }
};

constexpr double kStandardGravity = 9.80665; ///< m/s^2 per g

} // namespace inertialab
