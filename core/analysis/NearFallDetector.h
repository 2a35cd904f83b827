#pragma once

#include "core/io/CalibratedStream.h"

#include <string>
#include <vector>

namespace inertialab {

/// Near-fall and fall candidates (docs/near-falls.md): a sudden loss of balance (the trunk's or
/// the pelvis's angular acceleration far beyond this person's ordinary movement in the rest of
/// the recording, and at least a physiological floor), then either the body upright again
/// within seconds (a near-fall) or the trunk or pelvis on the floor and still (a fall).
/// Movements that end sitting or bent over are neither; the smooth, voluntary movements of
/// ADLs, however large, do not start one.
class NearFallDetector {
public:
    struct Params {
        double lowPassHz = 5.0;          ///< gyro smoothing before differentiating, Hz
        double motionDegS = 10.0;        ///< |w| above this is movement (the baseline's samples)
        double baselinePercentile = 0.9; ///< of the movement samples: the person's usual level
        double alphaFactor = 2.0;        ///< angular acceleration beyond this x baseline ...
        double alphaFloorDegS2 = 600.0;  ///< ... and beyond this, deg/s^2
        double omegaFloorDegS = 60.0;    ///< the trunk or pelvis must also turn this fast, deg/s
        double excludeAroundS = 3.0;     ///< the baseline leaves out this much either side, s
                                         ///< (< 0: leaves out nothing, for comparison)
        double recoverWithinS = 5.0;     ///< upright again within this after the peak, s
        double uprightDeg = 30.0;        ///< trunk and pelvis within this of before the event
        double thighUprightDeg = 45.0;   ///< thighs within this of before (not seated)
        double steadyDegS = 60.0;        ///< ... turning slower than this (walking on is fine)
        double holdUprightS = 0.5;       ///< ... for at least this long, s
        double downDeg = 60.0;           ///< trunk and pelvis this far from before: on the floor
        double stillDownDegS = 30.0;     ///< ... turning slower than this ...
        double holdDownS = 1.0;          ///< ... for this long: a fall, s
        double fallOmegaDegS = 150.0;    ///< ... after turning at least this fast, deg/s
        double mergeS = 2.0; ///< an excursion beyond the floor, judged as one: at most, s
    };

    enum class Kind { NearFall, Fall };

    struct Candidate {
        Kind kind = Kind::NearFall;
        std::size_t begin = 0; ///< first sample (loss of balance begins)
        std::size_t end = 0;   ///< one past the last (upright again, or down and still)
        std::size_t peak = 0;  ///< sample of the largest angular acceleration over threshold
        double score = 0.0;    ///< that acceleration over its threshold (>= 1)
        std::string trigger;   ///< "trunk" or "pelvis": which node's acceleration decided
        double peakAlphaDegS2 = 0.0;
        double peakOmegaDegS = 0.0;    ///< the trunk's (or the pelvis's) largest angular speed
        double peakWaistAccG = 0.0;    ///< largest | |a| - 1 g | at the waist, g (0: no waist)
        double peakLegOmegaDegS = 0.0; ///< the fastest leg segment around it (a step), deg/s
        double thresholdDegS2 = 0.0;   ///< the threshold this peak was judged against
        double recoveredAfterS = 0.0;  ///< peak to upright again (near-falls), s
        double downAfterS = 0.0;       ///< peak to down and still (falls), s
        std::string reason;            ///< the evidence in words, for the review panel
    };

    /// The person's level over the whole recording (the review panel's context); each
    /// candidate is judged against the level without its own surroundings.
    struct Baseline {
        double alphaDegS2 = 0.0; ///< trunk angular acceleration, the percentile over movement
        double omegaDegS = 0.0;
        double waistAccG = 0.0;
        double alphaThresholdDegS2 = 0.0;
    };

    struct Result {
        Baseline baseline;
        std::vector<Candidate> candidates;
    };

    /// Synchronized streams (the same samples), zero error removed, at one rate. The trunk is
    /// required; the waist and the legs (thighs, calves) are used where the session has them.
    struct Inputs {
        const CalibratedStream* trunk = nullptr;
        const CalibratedStream* waist = nullptr;
        std::vector<const CalibratedStream*> thighs;
        std::vector<const CalibratedStream*> calves;
    };

    static Result detect(const Inputs& inputs, double rateHz, const Params& params);
    static Result detect(const Inputs& inputs, double rateHz)
    {
        return detect(inputs, rateHz, Params{});
    }
};

/// "near-fall" or "fall".
const char* toKey(NearFallDetector::Kind kind);

} // namespace inertialab
