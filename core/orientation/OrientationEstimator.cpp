#include "core/orientation/OrientationEstimator.h"

#include "core/Error.h"

namespace inertialab {

std::vector<Eigen::Quaterniond> OrientationEstimator::track(const std::vector<Eigen::Vector3d>& gyr,
                                                            const std::vector<Eigen::Vector3d>& acc,
                                                            const Eigen::Quaterniond& initial)
{
    requireSameLength(gyr, acc);
    std::vector<Eigen::Quaterniond> out(gyr.size());
    reset(initial);
    for (std::size_t i = 0; i < gyr.size(); ++i) {
        requireFinite(gyr[i], acc[i], i);
        update(gyr[i], acc[i]);
        out[i] = orientation();
    }
    return out;
}

void OrientationEstimator::requireSameLength(const std::vector<Eigen::Vector3d>& gyr,
                                             const std::vector<Eigen::Vector3d>& acc)
{
    if (gyr.size() != acc.size()) {
        throw Error("the gyroscope has " + std::to_string(gyr.size()) +
                    " samples but the accelerometer " + std::to_string(acc.size()) +
                    "; an orientation needs both at every sample.");
    }
}

void OrientationEstimator::requireFinite(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc,
                                         std::size_t sample)
{
    if (!gyr.allFinite() || !acc.allFinite()) {
        throw FormatError("sample " + std::to_string(sample) +
                              ": the gyroscope or accelerometer value is not a finite number, "
                              "so no orientation can be estimated from it.",
                          {}, static_cast<std::int64_t>(sample), Error::Where::Sample);
    }
}

} // namespace inertialab
