#pragma once

#include <algorithm>

namespace inertialab {

/// The minimum-jerk profile from 0 to 1 (10u^3 - 15u^4 + 6u^5) for u in [0, 1], clamped
/// outside: zero velocity and acceleration at both ends, as human point-to-point moves.
inline double minimumJerk(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

} // namespace inertialab
