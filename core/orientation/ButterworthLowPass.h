#pragma once

#include <cmath>
#include <numbers>

namespace inertialab {

/// Second-order Butterworth low-pass by the bilinear transform with pre-warping, in transposed
/// direct form II. The cut-off is sqrt(2) / (2 pi tau) Hz for a time constant tau in seconds (the
/// convention of Laidig & Seel's VQF). Value is any vector-like type with scalar multiplication
/// (double, Eigen vectors). Run it forwards and then backwards over a recording for zero phase.
template <typename Value> class ButterworthLowPass {
public:
    ButterworthLowPass(double tauS, double periodS)
    {
        const double fc = std::numbers::sqrt2 / (2.0 * std::numbers::pi * tauS);
        const double k = std::tan(std::numbers::pi * fc * periodS);
        const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
        b0_ = k * k * norm;
        b1_ = 2.0 * b0_;
        b2_ = b0_;
        a1_ = 2.0 * (k * k - 1.0) * norm;
        a2_ = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
    }

    /// The state of a filter that has seen `steady` for ever, so the output starts there.
    void reset(const Value& steady)
    {
        z1_ = steady * (1.0 - b0_);
        z2_ = steady * (b2_ - a2_);
    }

    Value filter(const Value& x)
    {
        Value y = b0_ * x + z1_;
        z1_ = b1_ * x - a1_ * y + z2_;
        z2_ = b2_ * x - a2_ * y;
        return y;
    }

    /// Zero phase over a whole recording, in place: forwards from the first value's steady
    /// state, then backwards from the last's (so neither end rings).
    template <typename Container> void filterForwardBackward(Container& values)
    {
        if (values.empty()) {
            return;
        }
        reset(values.front());
        for (auto& v : values) {
            v = filter(v);
        }
        reset(values.back());
        for (auto it = values.rbegin(); it != values.rend(); ++it) {
            *it = filter(*it);
        }
    }

private:
    double b0_ = 0, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
    Value z1_{};
    Value z2_{};
};

} // namespace inertialab
