#pragma once

#include "core/Time.h"

#include <string>

namespace inertialab {

/// One annotation: an interval, or an instant when end == begin, on the workbench's timeline
/// (ns from the timeline's zero, the sensors' common begin). The label comes from the set's
/// controlled vocabulary; the tier groups annotations by purpose or by reviewer.
struct Annotation {
    std::string id; ///< unique within its set ("a12"); assigned by AnnotationSet::add
    std::string tier;
    std::string label;
    TimeNs begin = 0;
    TimeNs end = 0;
    std::string text;     ///< free text
    std::string author;   ///< who made or last changed it
    std::string created;  ///< ISO 8601 UTC, "2026-12-14T01:20:00Z"
    std::string modified; ///< ISO 8601 UTC

    bool isInstant() const { return end == begin; }
    TimeRange range() const { return {begin, end}; }
    bool operator==(const Annotation&) const = default;
};

} // namespace inertialab
