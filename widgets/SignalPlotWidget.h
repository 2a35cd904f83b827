#pragma once

#include "core/Time.h"
#include "core/io/CalibratedStream.h"
#include "widgets/TimeSeriesPlot.h"

namespace inertialab {

/// One node's calibrated signals over session time: specific force (m/s^2, top) and angular rate
/// (deg/s, bottom), x/y/z in red/green/blue, with a vertical line at the timeline cursor.
class SignalPlotWidget : public TimeSeriesPlot {
    Q_OBJECT
public:
    explicit SignalPlotWidget(QWidget* parent = nullptr);

    /// Shows a stream; `offset` is the session time of its first sample.
    void setStream(const CalibratedStream& stream, TimeNs offset = 0);
};

} // namespace inertialab
