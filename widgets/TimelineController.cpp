#include "widgets/TimelineController.h"

#include <algorithm>

namespace inertialab {

TimelineController::TimelineController(QObject* parent)
    : QObject(parent)
{
}

void TimelineController::setRange(TimeRange range)
{
    range_ = range;
    emit rangeChanged(range_);
    setCursor(cursor_);
}

void TimelineController::setCursor(TimeNs t)
{
    const TimeNs clamped =
        range_.isEmpty() ? range_.begin : std::clamp(t, range_.begin, range_.end);
    if (clamped == cursor_) {
        return;
    }
    cursor_ = clamped;
    emit cursorChanged(cursor_);
}

} // namespace inertialab
