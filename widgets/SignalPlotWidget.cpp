#include "widgets/SignalPlotWidget.h"

#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <numbers>

namespace inertialab {
namespace {

const QColor kAxisColors[3] = {QColor(220, 50, 47), QColor(40, 160, 60), QColor(38, 110, 210)};
const char* const kAxisNames[3] = {"x", "y", "z"};

QCPItemStraightLine* makeCursor(QCustomPlot* plot, QCPAxisRect* rect)
{
    auto* line = new QCPItemStraightLine(plot);
    line->setClipAxisRect(rect);
    line->point1->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    line->point2->setAxes(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    line->setPen(QPen(QColor(80, 80, 80), 1.0, Qt::DashLine));
    line->point1->setCoords(0, 0);
    line->point2->setCoords(0, 1);
    return line;
}

} // namespace

SignalPlotWidget::SignalPlotWidget(QWidget* parent)
    : QWidget(parent)
    , plot_(new QCustomPlot(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(plot_);
    plot_->setObjectName("signalPlot");
    plot_->setMinimumHeight(200);

    plot_->plotLayout()->clear();
    accRect_ = new QCPAxisRect(plot_);
    gyrRect_ = new QCPAxisRect(plot_);
    plot_->plotLayout()->addElement(0, 0, accRect_);
    plot_->plotLayout()->addElement(1, 0, gyrRect_);
    // Equal left margins keep the two time axes aligned sample for sample.
    auto* margins = new QCPMarginGroup(plot_);
    accRect_->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    gyrRect_->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    accRect_->axis(QCPAxis::atLeft)->setLabel(tr("acc (m/s²)"));
    gyrRect_->axis(QCPAxis::atLeft)->setLabel(tr("gyro (deg/s)"));
    gyrRect_->axis(QCPAxis::atBottom)->setLabel(tr("session time (s)"));
    // Zooming or panning either rect moves both time axes together.
    connect(accRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
            gyrRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    connect(gyrRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
            accRect_->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
    for (QCPAxisRect* rect : {accRect_, gyrRect_}) {
        rect->setRangeDrag(Qt::Horizontal);
        rect->setRangeZoom(Qt::Horizontal);
        for (int a = 0; a < 3; ++a) {
            QCPGraph* g =
                plot_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            g->setPen(QPen(kAxisColors[a], 1.0));
            g->setName(kAxisNames[a]);
        }
    }
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    accCursor_ = makeCursor(plot_, accRect_);
    gyrCursor_ = makeCursor(plot_, gyrRect_);
    accCursor_->setVisible(false);
    gyrCursor_->setVisible(false);
}

void SignalPlotWidget::setStream(const CalibratedStream& stream, TimeNs offset)
{
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    const auto n = static_cast<qsizetype>(stream.size());
    QVector<double> t(n);
    for (qsizetype i = 0; i < n; ++i) {
        t[i] = toSeconds(stream.time[static_cast<std::size_t>(i)] + offset);
    }
    for (int a = 0; a < 3; ++a) {
        QVector<double> acc(n);
        QVector<double> gyr(n);
        for (qsizetype i = 0; i < n; ++i) {
            acc[i] = stream.acc[static_cast<std::size_t>(i)][a];
            gyr[i] = stream.gyr[static_cast<std::size_t>(i)][a] * kDegPerRad;
        }
        plot_->graph(a)->setData(t, acc, true);
        plot_->graph(3 + a)->setData(t, gyr, true);
    }
    for (QCPAxisRect* rect : {accRect_, gyrRect_}) {
        for (QCPGraph* g : rect->graphs()) {
            g->rescaleAxes(g != rect->graphs().first());
        }
        QCPAxis* y = rect->axis(QCPAxis::atLeft);
        const double pad = 0.06 * std::max(y->range().size(), 1e-3); // keep peaks off the frame
        y->setRange(y->range().lower - pad, y->range().upper + pad);
    }
    accCursor_->setVisible(n > 0);
    gyrCursor_->setVisible(n > 0);
    plot_->replot();
}

void SignalPlotWidget::clear()
{
    for (int i = 0; i < plot_->graphCount(); ++i) {
        plot_->graph(i)->data()->clear();
    }
    accCursor_->setVisible(false);
    gyrCursor_->setVisible(false);
    plot_->replot();
}

void SignalPlotWidget::setCursor(TimeNs t)
{
    const double x = toSeconds(t);
    for (QCPItemStraightLine* line : {accCursor_, gyrCursor_}) {
        line->point1->setCoords(x, 0);
        line->point2->setCoords(x, 1);
    }
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

double SignalPlotWidget::cursorSeconds() const
{
    return accCursor_->point1->coords().x();
}

int SignalPlotWidget::graphPointCount() const
{
    int total = 0;
    for (int i = 0; i < plot_->graphCount(); ++i) {
        total += plot_->graph(i)->dataCount();
    }
    return total;
}

} // namespace inertialab
