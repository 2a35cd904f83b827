#pragma once

#include "core/io/CalibratedStream.h"

#include <string>
#include <vector>

namespace inertialab {

/// Near-fall candidates from the trunk (back) and waist nodes (docs/near-falls.md): a sudden
/// loss of balance (the trunk's angular acceleration, angular speed or the waist's acceleration
/// far beyond this person's own ADL baseline in the same recording) followed within seconds by
/// the trunk coming back to upright. Movements that end lying down or sitting are not
/// candidates; neither are the smooth, voluntary movements of ADLs, however large.
class NearFallDetector {
public:
    struct Params {
        double lowPassHz = 5.0;          ///< gyro smoothing before differentiating, Hz
        double motionDegS = 10.0;        ///< |w| of the trunk above this is movement (baseline)
        double baselinePercentile = 0.9; ///< of the movement samples: the person's ADL level
        double alphaFactor = 3.0;        ///< trunk angular acceleration beyond this x baseline
        double alphaFloorDegS2 = 600.0;  ///< ... and beyond this, deg/s^2
        double omegaFloorDegS = 60.0;    ///< the trunk must also turn at least this fast, deg/s
        double recoverWithinS = 3.0;     ///< upright again within this after the peak, s
        double uprightDeg = 20.0;        ///< trunk within this of its attitude before the event
        double holdUprightS = 0.5;       ///< ... for at least this long, s
        double mergeS = 2.0;             ///< peaks closer than this are one candidate, s
    };

    struct Candidate {
        std::size_t begin = 0; ///< first sample (loss of balance begins)
        std::size_t end = 0;   ///< one past the last (upright again)
        std::size_t peak = 0;  ///< sample of the largest trunk angular acceleration
        double score = 0.0;    ///< peak trunk angular acceleration over its threshold (>= 1)
        double peakAlphaDegS2 = 0.0;
        double peakOmegaDegS = 0.0;
        double peakWaistAccG = 0.0; ///< largest | |a| - 1 g | at the waist, g
        double recoveredAfterS = 0.0;
        std::string reason; ///< the evidence in words, for the review panel
    };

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

    /// `trunk` and `waist` synchronized (the same samples), zero error removed, at `rateHz`.
    static Result detect(const CalibratedStream& trunk, const CalibratedStream& waist,
                         double rateHz, const Params& params);
    static Result detect(const CalibratedStream& trunk, const CalibratedStream& waist,
                         double rateHz)
    {
        return detect(trunk, waist, rateHz, Params{});
    }
};

} // namespace inertialab
