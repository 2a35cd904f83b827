#pragma once

#include "core/Time.h"

#include <algorithm>
#include <cmath>

namespace inertialab {

/// The one mapping between the visible part of the timeline and pixels across a widget, shared
/// by the annotation track and the phase strip (no Qt, so tests check it without a GUI).
/// `view.begin` is at x = 0 and `view.end` at x = widthPx.
struct TimeAxis {
    TimeRange view;
    double widthPx = 0.0;

    /// Pixels from the left edge; times outside the view fall outside [0, widthPx]. 0 for an
    /// empty view.
    double xOf(TimeNs t) const
    {
        if (view.isEmpty()) {
            return 0.0;
        }
        return widthPx * static_cast<double>(t - view.begin) / static_cast<double>(view.duration());
    }

    /// The time under pixel x, held inside the view (a click left of the widget is its start).
    TimeNs timeAt(double x) const
    {
        if (view.isEmpty() || widthPx <= 0.0) {
            return view.begin;
        }
        const double f = std::clamp(x / widthPx, 0.0, 1.0);
        return view.begin +
               static_cast<TimeNs>(std::llround(f * static_cast<double>(view.duration())));
    }
};

} // namespace inertialab
