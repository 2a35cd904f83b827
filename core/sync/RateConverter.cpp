#include "core/sync/RateConverter.h"

#include "core/orientation/ButterworthLowPass.h"

#include <cmath>
#include <numbers>

namespace inertialab {

CalibratedStream RateConverter::convert(const CalibratedStream& stream, double fromHz, double toHz)
{
    CalibratedStream in = stream;
    if (toHz < fromHz) {
        const double cutoffHz = 0.4 * toHz;
        const double tauS = std::numbers::sqrt2 / (2.0 * std::numbers::pi * cutoffHz);
        ButterworthLowPass<Eigen::Vector3d>(tauS, 1.0 / fromHz).filterForwardBackward(in.acc);
        ButterworthLowPass<Eigen::Vector3d>(tauS, 1.0 / fromHz).filterForwardBackward(in.gyr);
    }
    CalibratedStream out;
    if (in.size() == 0) {
        return out;
    }
    const TimeNs last = in.time.back();
    const double periodNs = 1e9 / toHz;
    const auto maxGapNs = static_cast<TimeNs>(std::llround(1.5e9 / fromHz));
    out.reserve(static_cast<std::size_t>(static_cast<double>(last) / periodNs) + 1);
    std::size_t j = 0; // in.time[j] <= t < in.time[j + 1]
    for (std::int64_t k = 0;; ++k) {
        const auto t = static_cast<TimeNs>(std::llround(static_cast<double>(k) * periodNs));
        if (t > last) {
            break;
        }
        while (j + 1 < in.size() && in.time[j + 1] <= t) {
            ++j;
        }
        if (j + 1 == in.size()) {
            out.time.push_back(t); // t == last
            out.acc.push_back(in.acc[j]);
            out.gyr.push_back(in.gyr[j]);
            break;
        }
        const TimeNs span = in.time[j + 1] - in.time[j];
        if (span > maxGapNs) {
            continue; // inside a dropped run
        }
        const double f = static_cast<double>(t - in.time[j]) / static_cast<double>(span);
        out.time.push_back(t);
        out.acc.push_back(in.acc[j] + f * (in.acc[j + 1] - in.acc[j]));
        out.gyr.push_back(in.gyr[j] + f * (in.gyr[j + 1] - in.gyr[j]));
    }
    return out;
}

} // namespace inertialab
