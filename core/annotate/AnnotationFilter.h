#pragma once

#include "core/annotate/Annotation.h"

#include <set>
#include <string>

namespace inertialab {

/// Which annotations to show or step through: by tier and by label. An empty set lets all
/// through.
struct AnnotationFilter {
    std::set<std::string> tiers;
    std::set<std::string> labels;

    bool accepts(const Annotation& a) const
    {
        return (tiers.empty() || tiers.count(a.tier) > 0) &&
               (labels.empty() || labels.count(a.label) > 0);
    }
};

} // namespace inertialab
