#include "core/body/StandingWindowFinder.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"

#include <cmath>
#include <numbers>

namespace inertialab {

namespace {
constexpr double kGravity = 9.80665; ///< m/s^2, standard gravity
} // namespace

std::vector<std::optional<StandingWindowFinder::Window>>
StandingWindowFinder::find(const std::vector<Node>& nodes, const BodyModel& model, double rateHz,
                           const StandingWindowParams& params)
{
    std::vector<std::optional<Window>> out(nodes.size());
    if (nodes.empty() || nodes.front().gyr == nullptr) {
        return out;
    }
    const std::size_t n = nodes.front().gyr->size();
    for (const Node& node : nodes) {
        if (node.gyr == nullptr || node.acc == nullptr || node.gyr->size() != n ||
            node.acc->size() != n) {
            throw Error("every node needs gyroscope and accelerometer samples of one length to "
                        "find where the subject stands.");
        }
    }
    const double maxRate = params.maxRateDegS * std::numbers::pi / 180.0;
    const double cosTilt = std::cos(params.maxTiltDeg * std::numbers::pi / 180.0);
    const auto minSamples = static_cast<std::size_t>(std::lround(params.minS * rateHz));
    auto still = [&](std::size_t i) {
        for (const Node& node : nodes) {
            if ((*node.gyr)[i].norm() > maxRate ||
                std::abs((*node.acc)[i].norm() - kGravity) > params.maxAccDevMs2) {
                return false;
            }
        }
        return true;
    };
    auto upright = [&](const Node& node, std::size_t begin, std::size_t end) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (std::size_t i = begin; i < end; ++i) {
            sum += (*node.acc)[i];
        }
        const Eigen::Vector3d expected =
            NodePlacement::nominalMount(node.location, model).conjugate() *
            Eigen::Vector3d::UnitZ();
        return sum.norm() > 1e-9 && sum.normalized().dot(expected) >= cosTilt;
    };
    std::size_t found = 0;
    for (std::size_t i = 0; i < n && found < nodes.size();) {
        if (!still(i)) {
            ++i;
            continue;
        }
        std::size_t end = i;
        while (end < n && still(end)) {
            ++end;
        }
        if (end - i >= minSamples) {
            for (std::size_t k = 0; k < nodes.size(); ++k) {
                if (!out[k] && upright(nodes[k], i, end)) {
                    out[k] = Window{i, end};
                    ++found;
                }
            }
        }
        i = end;
    }
    return out;
}

} // namespace inertialab
