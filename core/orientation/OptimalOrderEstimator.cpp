#include "core/orientation/OptimalOrderEstimator.h"

namespace inertialab {

void OptimalOrderEstimator::reset(const Eigen::Quaterniond& initial)
{
    q_ = initial.normalized();
    wins_.fill(0);
    last_ = RotationOrder::ZXY;
}

void OptimalOrderEstimator::update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc)
{
    const ElementaryRotations e = ElementaryRotations::of(gyr, periodS_);
    std::size_t best = 4; // Z-X-Y when the accelerometer says nothing (free fall)
    if (acc.squaredNorm() > 1e-12) {
        // Gravity's reaction (what a resting accelerometer reads, earth z) in the body frame:
        // the third row of the body-to-earth rotation.
        const double w = q_.w();
        const double x = q_.x();
        const double y = q_.y();
        const double z = q_.z();
        const Eigen::Vector3d up(2.0 * (x * z - w * y), 2.0 * (y * z + w * x),
                                 1.0 - 2.0 * (x * x + y * y));
        // Both predictions and `up` are unit vectors, so the smallest |g_n - a/|a|| (eq 3.15)
        // is the largest g_n . a: no square root or division needed.
        double bestDot = -1e300;
        for (std::size_t n = 0; n < kAllRotationOrders.size(); ++n) {
            const double dot = e.inverseRotate(kAllRotationOrders[n], up).dot(acc);
            if (dot > bestDot) {
                bestDot = dot;
                best = n;
            }
        }
    }
    last_ = kAllRotationOrders[best];
    ++wins_[best];
    q_ = q_ * e.compose(last_);
    // First-order renormalisation: the norm moves by ~1e-16 per sample, no sqrt needed.
    q_.coeffs() *= 1.5 - 0.5 * q_.squaredNorm();
}

std::vector<Eigen::Quaterniond>
OptimalOrderEstimator::track(const std::vector<Eigen::Vector3d>& gyr,
                             const std::vector<Eigen::Vector3d>& acc,
                             const Eigen::Quaterniond& initial)
{
    requireSameLength(gyr, acc);
    orders_.clear();
    orders_.reserve(gyr.size()); // no allocation inside the loop
    std::vector<Eigen::Quaterniond> out(gyr.size());
    reset(initial);
    for (std::size_t i = 0; i < gyr.size(); ++i) {
        requireFinite(gyr[i], acc[i], i);
        update(gyr[i], acc[i]);
        out[i] = q_;
        orders_.push_back(last_);
    }
    return out;
}

} // namespace inertialab
