#pragma once

#include "core/Time.h"
#include "core/io/CalibratedStream.h"

#include <QWidget>

class QCustomPlot;
class QCPAxisRect;
class QCPItemStraightLine;

namespace inertialab {

/// One node's calibrated signals over session time: specific force (m/s^2, top) and angular rate
/// (deg/s, bottom), x/y/z in red/green/blue, with a vertical line at the timeline cursor.
class SignalPlotWidget : public QWidget {
    Q_OBJECT
public:
    explicit SignalPlotWidget(QWidget* parent = nullptr);

    /// Shows a stream; `offset` is the session time of its first sample.
    void setStream(const CalibratedStream& stream, TimeNs offset = 0);
    void clear();
    void setCursor(TimeNs t);
    /// Where the cursor line is drawn, s of session time.
    double cursorSeconds() const;

    QCustomPlot* plot() const { return plot_; }
    int graphPointCount() const;

private:
    QCustomPlot* plot_;
    QCPAxisRect* accRect_;
    QCPAxisRect* gyrRect_;
    QCPItemStraightLine* accCursor_;
    QCPItemStraightLine* gyrCursor_;
};

} // namespace inertialab
