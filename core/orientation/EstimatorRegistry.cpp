#include "core/orientation/EstimatorRegistry.h"

#include "core/Error.h"
#include "core/orientation/ExactIntegrator.h"
#include "core/orientation/GravityFilter.h"
#include "core/orientation/OptimalOrderEstimator.h"
#include "core/orientation/RecordingSmoother.h"
#include "core/orientation/RotationOrder.h"
#include "core/orientation/SingleOrderEstimator.h"

namespace inertialab {

std::vector<std::string> EstimatorRegistry::ids()
{
    return {"single", "optimal", "exact", "filter", "smoother"};
}

std::vector<EstimatorRegistry::Choice> EstimatorRegistry::choices()
{
    const std::string order = toString(SingleOrderEstimator::kThesisOrder);
    std::vector<Choice> out = {
        {"smoother", "Smoother (whole recording)",
         "Uses the whole recording, before and after each moment, and every moment the node is "
         "still to correct the gyroscope's drift: the most accurate, for review after the "
         "session."},
        {"filter", "Filter (causal)",
         "Uses only what came before each moment, as a live system must: the gyroscope's turns, "
         "pulled towards gravity as the accelerometer measures it."},
        {"optimal", "Thesis: optimal",
         "The thesis's method (3.2): the gyroscope's turns applied, at each sample, in the order "
         "that agrees best with gravity; nothing else corrects it, so it drifts over minutes."},
        {"exact", "Gyroscope only (exact)",
         "The gyroscope alone, integrated exactly: nothing corrects it, so it drifts with the "
         "gyroscope's bias (a reference for how much the others correct)."},
        {"single", "Thesis: single, " + order,
         "The thesis's first method (3.1): the gyroscope's turns applied in one fixed order (" +
             order + "); it drifts, and the fixed order adds errors in fast movements."}};
    // Z-Y-X (the aerospace convention) next, then the others in alphabetical order.
    std::vector<RotationOrder> others = {RotationOrder::ZYX};
    for (RotationOrder o : kAllRotationOrders) {
        if (o != SingleOrderEstimator::kThesisOrder && o != RotationOrder::ZYX) {
            others.push_back(o);
        }
    }
    for (RotationOrder o : others) {
        out.push_back({"single:" + toString(o), "Thesis: single, " + toString(o),
                       "The thesis's first method (3.1) in the order " + toString(o) +
                           " instead of " + order + "."});
    }
    return out;
}

std::unique_ptr<OrientationEstimator> EstimatorRegistry::create(const std::string& id,
                                                                double periodS)
{
    if (id == "exact") {
        return std::make_unique<ExactIntegrator>(periodS);
    }
    if (id == "filter") {
        return std::make_unique<GravityFilter>(periodS);
    }
    if (id == "smoother") {
        return std::make_unique<RecordingSmoother>(periodS);
    }
    if (id == "optimal") {
        return std::make_unique<OptimalOrderEstimator>(periodS);
    }
    // "single" takes the thesis's comparison order; "single:Z-Y-X" and the like choose one.
    if (id == "single") {
        return std::make_unique<SingleOrderEstimator>(periodS);
    }
    if (id.starts_with("single:")) {
        if (const auto order = rotationOrderFromString(id.substr(7))) {
            return std::make_unique<SingleOrderEstimator>(periodS, *order);
        }
        throw Error("unknown rotation order in \"" + id +
                    "\"; the orders are X-Y-Z, X-Z-Y, Y-X-Z, Y-Z-X, Z-X-Y, Z-Y-X.");
    }
    std::string known;
    for (const std::string& k : ids()) {
        known += (known.empty() ? "" : ", ") + k;
    }
    throw Error("unknown orientation estimator \"" + id + "\"; known: " + known + ".");
}

} // namespace inertialab
