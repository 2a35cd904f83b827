#pragma once

#include "core/Time.h"

#include <QObject>

namespace inertialab {

/// The one owner of the session's time cursor and its range; plots, the 3D view, the timeline
/// bar (and later video and annotations) follow its signals. Times are ns (core/Time.h).
class TimelineController : public QObject {
    Q_OBJECT
public:
    explicit TimelineController(QObject* parent = nullptr);

    TimeRange range() const { return range_; }
    TimeNs cursor() const { return cursor_; }

public slots:
    /// The session's extent; the cursor is clamped into it.
    void setRange(inertialab::TimeRange range);
    void setCursor(inertialab::TimeNs t);

signals:
    void rangeChanged(inertialab::TimeRange range);
    void cursorChanged(inertialab::TimeNs t);

private:
    TimeRange range_;
    TimeNs cursor_ = 0;
};

} // namespace inertialab
