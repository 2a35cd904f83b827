#include "app/OpenBenchmark.h"

#include "app/MainWindow.h"
#include "app/PoseWorkspace.h"
#include "app/SessionLoader.h"
#include "widgets/SignalPlotWidget.h"
#include "widgets/VtkSceneWidget.h"

#include <QApplication>
#include <QComboBox>
#include <QJsonDocument>
#include <qcustomplot.h>

#include <cstdio>
#include <sys/resource.h>
#include <utility>

namespace inertialab {

OpenBenchmark::OpenBenchmark(MainWindow* window, QString session)
    : QObject(window)
    , window_(window)
    , session_(std::move(session))
{
    connect(window_, &MainWindow::sessionFailed, this, &OpenBenchmark::fail);
}

void OpenBenchmark::start()
{
    open(false, [this] {
        out_["open_ms"] = drawnMs();
        open(true, [this] {
            open(true, [this] {
                out_["open_warm_ms"] = loadedMs_;
                out_["first_frame_ms"] = drawnMs();
                const QString shown = window_->poseWorkspace()->poseEstimator();
                QComboBox* choice = window_->poseWorkspace()->estimatorChoice();
                QString other;
                for (int i = 0; i < choice->count() && other.isEmpty(); ++i) {
                    if (choice->itemData(i).toString() != shown) {
                        other = choice->itemData(i).toString();
                    }
                }
                show(other, [this, shown, other] {
                    out_["switch_computed_ms"] = drawnMs();
                    out_["switched_to"] = other;
                    show(shown, [this] {
                        out_["switch_cached_ms"] = drawnMs();
                        finish();
                    });
                });
            });
        });
    });
}

void OpenBenchmark::open(bool diskCache, std::function<void()> then)
{
    window_->sessionLoader()->setDiskCache(diskCache);
    connect(
        window_, &MainWindow::sessionLoaded, this,
        [this, then = std::move(then)]() mutable {
            loadedMs_ = static_cast<double>(clock_.nsecsElapsed()) / 1e6;
            whenPoseSettled(std::move(then));
        },
        Qt::SingleShotConnection);
    clock_.start();
    window_->openSession(session_);
}

void OpenBenchmark::show(const QString& estimator, std::function<void()> then)
{
    whenPoseSettled(std::move(then));
    clock_.start();
    window_->poseWorkspace()->setEstimator(estimator);
}

void OpenBenchmark::whenPoseSettled(std::function<void()> then)
{
    connect(
        window_->poseWorkspace(), &PoseWorkspace::poseSettled, this,
        [this, then = std::move(then)] {
            if (window_->poseWorkspace()->pose() == nullptr) {
                fail(QStringLiteral("the body could not be computed"));
                return;
            }
            then();
        },
        Qt::SingleShotConnection);
}

double OpenBenchmark::drawnMs()
{
    // Rendered and read back: what the user sees, and then certainly finished.
    (void)window_->sceneView()->grabFramebuffer();
    (void)window_->poseWorkspace()->signalPlot()->plot()->grab();
    return static_cast<double>(clock_.nsecsElapsed()) / 1e6;
}

void OpenBenchmark::finish()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    out_["session"] = session_;
    out_["frames"] = static_cast<qint64>(window_->poseWorkspace()->pose()->pose.size());
    out_["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB
    std::printf("%s\n", QJsonDocument(out_).toJson(QJsonDocument::Indented).constData());
    std::fflush(stdout);
    QApplication::exit(0);
}

void OpenBenchmark::fail(const QString& message)
{
    std::fprintf(stderr, "inertialab: %s\n", message.toLocal8Bit().constData());
    QApplication::exit(1);
}

} // namespace inertialab
