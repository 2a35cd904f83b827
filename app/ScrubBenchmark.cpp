#include "app/ScrubBenchmark.h"

#include "app/MainWindow.h"
#include "app/PoseWorkspace.h"
#include "widgets/SignalPlotWidget.h"
#include "widgets/TimelineController.h"
#include "widgets/VtkSceneWidget.h"

#include <QApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <qcustomplot.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace inertialab {

ScrubBenchmark::ScrubBenchmark(MainWindow* window, int steps)
    : QObject(window)
    , window_(window)
    , steps_(std::max(10, steps))
{
    connect(window_, &MainWindow::sessionFailed, this, &ScrubBenchmark::fail);
    connect(window_->poseWorkspace(), &PoseWorkspace::poseSettled, this, [this] {
        if (window_->poseWorkspace()->pose() == nullptr) {
            fail(QStringLiteral("the body could not be computed"));
            return;
        }
        run();
    });
}

void ScrubBenchmark::start()
{
    sinceOpen_.start();
}

void ScrubBenchmark::fail(const QString& message)
{
    std::fprintf(stderr, "inertialab: %s\n", message.toLocal8Bit().constData());
    QApplication::exit(1);
}

void ScrubBenchmark::run()
{
    disconnect(window_, nullptr, this, nullptr);
    VtkSceneWidget* scene = window_->sceneView();
    QCustomPlot* plot = window_->poseWorkspace()->signalPlot()->plot();
    // The first frame drawn ends the opening.
    (void)scene->grabFramebuffer();
    (void)plot->grab();
    const double openMs = static_cast<double>(sinceOpen_.nsecsElapsed()) / 1e6;

    TimelineController* t = window_->timeline();
    const TimeRange range = t->range();
    std::vector<double> ms;
    std::vector<double> sceneMs;
    std::vector<double> plotMs;
    ms.reserve(static_cast<std::size_t>(steps_));
    QElapsedTimer clock;
    QElapsedTimer part;
    for (int i = 0; i < steps_; ++i) {
        // Across the whole session, not in order: every step moves far (worst for caches).
        const std::int64_t k = (static_cast<std::int64_t>(i) * 7919) % steps_;
        const TimeNs at = range.begin + range.duration() * k / steps_;
        clock.start();
        t->setCursor(at);
        // Rendered and read back (what the user sees, and then certainly finished).
        part.start();
        (void)scene->grabFramebuffer();
        sceneMs.push_back(static_cast<double>(part.nsecsElapsed()) / 1e6);
        // Painted: the cursor moved on its own layer (TimeSeriesPlot::setCursor).
        part.start();
        (void)plot->grab();
        plotMs.push_back(static_cast<double>(part.nsecsElapsed()) / 1e6);
        ms.push_back(static_cast<double>(clock.nsecsElapsed()) / 1e6);
    }
    for (auto* v : {&ms, &sceneMs, &plotMs}) {
        std::sort(v->begin(), v->end());
    }
    auto quantileOf = [](const std::vector<double>& v, double q) {
        return v[std::min(v.size() - 1,
                          static_cast<std::size_t>(q * static_cast<double>(v.size())))];
    };
    auto quantile = [&](double q) { return quantileOf(ms, q); };
    QJsonObject out{{"session", window_->windowTitle()},
                    {"frames", static_cast<qint64>(window_->poseWorkspace()->pose()->pose.size())},
                    {"duration_s", toSeconds(range.duration())},
                    {"steps", steps_},
                    {"open_ms", openMs},
                    {"p50_ms", quantile(0.50)},
                    {"p95_ms", quantile(0.95)},
                    {"max_ms", ms.back()},
                    {"scene_p95_ms", quantileOf(sceneMs, 0.95)},
                    {"plots_p95_ms", quantileOf(plotMs, 0.95)}};
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
    std::fflush(stdout);
    QApplication::exit(0);
}

} // namespace inertialab
