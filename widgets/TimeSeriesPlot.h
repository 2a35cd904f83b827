#pragma once

#include "core/Time.h"

#include <QColor>
#include <QString>
#include <QVector>
#include <QWidget>

#include <optional>
#include <vector>

class QCustomPlot;
class QLabel;
class QCPAxisRect;
class QCPMarginGroup;
class QCPItemStraightLine;
class QMouseEvent;

namespace inertialab {

/// Stacked plots over session time (QCustomPlot): one row per quantity, their time axes
/// aligned and zoomed and panned together (wheel and drag, horizontally), a dashed line at the
/// timeline cursor in every row, and a click (without dragging) asks to seek there. Long
/// series draw fast: QCustomPlot's adaptive sampling keeps each pixel column's minimum and
/// maximum.
class TimeSeriesPlot : public QWidget {
    Q_OBJECT
public:
    struct Series {
        QString name;
        QColor color;
        QVector<double> y;
    };
    struct Row {
        QString label; ///< the y axis, with its unit
        std::vector<Series> series;
    };

    explicit TimeSeriesPlot(QWidget* parent = nullptr);

    /// Replaces every row; `t` (s of session time) is shared by all series. The time axis keeps
    /// the user's zoom when the span is the same as before (a recomputed body).
    void setRows(const QVector<double>& t, const std::vector<Row>& rows);
    /// No rows; `hint`, when given, says in the plot's place why (and what to do).
    void clear(const QString& hint = {});
    /// The hint shown instead of the plot; empty while rows are shown.
    QString hint() const;
    void setCursor(TimeNs t);
    /// The time span shown (the workbench's one visible range: the timeline's); kept for
    /// the rows set later. Does not emit visibleRangeChanged().
    void setVisibleRange(TimeRange view);
    /// Where the cursor line is drawn, s of session time.
    double cursorSeconds() const;
    QCustomPlot* plot() const { return plot_; }
    int rowCount() const { return static_cast<int>(rects_.size()); }
    int graphPointCount() const;
    /// The x pixel of a session time in the first row (tests click there).
    int pixelOf(double seconds) const;

signals:
    /// The user clicked a plot at this session time.
    void seekRequested(inertialab::TimeNs t);
    /// The user zoomed or panned the time axis (wheel, drag) to this span of session time.
    void visibleRangeChanged(inertialab::TimeRange view);

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void rebuild(int rows);
    void fitTicks();

    QCustomPlot* plot_;
    QLabel* hint_;
    QCPMarginGroup* margins_; ///< one for the widget's life: rows join and leave it
    std::vector<QCPAxisRect*> rects_;
    std::vector<QCPItemStraightLine*> cursors_;
    double cursorS_ = 0.0;
    std::optional<TimeRange> view_; ///< what setVisibleRange() asked for
    bool quiet_ = false;            ///< the axis changes by our hand: not the user's
    QPoint pressedAt_;
};

} // namespace inertialab
