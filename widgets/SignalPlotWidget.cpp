#include "widgets/SignalPlotWidget.h"

#include <qcustomplot.h>

#include <numbers>

namespace inertialab {
namespace {
const QColor kAxisColors[3] = {QColor(220, 50, 47), QColor(40, 160, 60), QColor(38, 110, 210)};
const char* const kAxisNames[3] = {"x", "y", "z"};
} // namespace

SignalPlotWidget::SignalPlotWidget(QWidget* parent)
    : TimeSeriesPlot(parent)
{
    plot()->setObjectName("signalPlot");
}

void SignalPlotWidget::setStream(const CalibratedStream& stream, TimeNs offset)
{
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    const auto n = static_cast<qsizetype>(stream.size());
    QVector<double> t(n);
    for (qsizetype i = 0; i < n; ++i) {
        t[i] = toSeconds(stream.time[static_cast<std::size_t>(i)] + offset);
    }
    Row acc{tr("acc (m/s²)"), {}};
    Row gyr{tr("gyro (deg/s)"), {}};
    for (int a = 0; a < 3; ++a) {
        QVector<double> va(n);
        QVector<double> vg(n);
        for (qsizetype i = 0; i < n; ++i) {
            va[i] = stream.acc[static_cast<std::size_t>(i)][a];
            vg[i] = stream.gyr[static_cast<std::size_t>(i)][a] * kDegPerRad;
        }
        acc.series.push_back({kAxisNames[a], kAxisColors[a], std::move(va)});
        gyr.series.push_back({kAxisNames[a], kAxisColors[a], std::move(vg)});
    }
    setRows(t, {acc, gyr});
}

} // namespace inertialab
