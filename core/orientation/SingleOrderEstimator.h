#pragma once

#include "core/orientation/OrientationEstimator.h"
#include "core/orientation/RotationOrder.h"

namespace inertialab {

/// `single`: the thesis's single rotation order algorithm (3.1). Per sample the three rates
/// become three angles (roll from x, pitch from y, yaw from z), the increment is their product
/// in one fixed order (default Z-X-Y), and it is composed on the body side, q <- q R_inc,
/// because a gyroscope measures about the moving body axes (the thesis's eq 3.12 composes on
/// the earth side, right only for rotations about fixed earth axes; docs/algorithms.md).
class SingleOrderEstimator : public OrientationEstimator {
public:
    /// The order the thesis compares the others against.
    static constexpr RotationOrder kThesisOrder = RotationOrder::ZXY;

    explicit SingleOrderEstimator(double periodS, RotationOrder order = kThesisOrder)
        : periodS_(periodS)
        , order_(order)
    {
    }
    std::string id() const override { return "single"; }
    void reset(const Eigen::Quaterniond& initial) override { q_ = initial.normalized(); }
    void update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc) override;
    Eigen::Quaterniond orientation() const override { return q_; }
    RotationOrder order() const { return order_; }

private:
    double periodS_;
    RotationOrder order_;
    Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
};

} // namespace inertialab
