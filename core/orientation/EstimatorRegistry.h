#pragma once

#include "core/orientation/OrientationEstimator.h"

#include <memory>
#include <string>
#include <vector>

namespace inertialab {

/// The estimators the CLI and the GUI offer, by id.
class EstimatorRegistry {
public:
    struct Choice {
        std::string id;    ///< what create() takes
        std::string label;       ///< what a menu shows
        std::string description; ///< what it does, in a sentence a clinician reads (tooltips)
    };

    static std::vector<std::string> ids();
    /// Every estimator a user can pick, as menus list them (the first is the default): each
    /// of ids(), and the thesis's single-order estimator in each of the other rotation orders.
    static std::vector<Choice> choices();
    /// Throws Error naming the known ids for an unknown one.
    static std::unique_ptr<OrientationEstimator> create(const std::string& id, double periodS);
};

} // namespace inertialab
