#pragma once

#include "core/body/BodyPose.h"

#include <string>
#include <vector>

namespace inertialab {

/// A labelled stretch of a motion, e.g. "repetition 2: sit down", in seconds from its start.
struct MotionPhase {
    std::string label;
    double begin = 0.0;
    double end = 0.0;
};

/// Continuous-time body motion that drives the virtual nodes. pose() must be smooth (C2) so
/// that accelerometers, which see second derivatives, get physical signals.
class MotionSource {
public:
    virtual ~MotionSource() = default;
    /// Seconds; pose() holds the last pose after it and the first before 0.
    virtual double duration() const = 0;
    virtual BodyPose pose(double t) const = 0;
    virtual std::vector<MotionPhase> phases() const { return {}; }
    virtual std::string description() const = 0;
};

} // namespace inertialab
