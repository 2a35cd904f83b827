#include "app/PlaybackBenchmark.h"

#include "app/MainWindow.h"
#include "app/PoseWorkspace.h"
#include "app/VideoPanel.h"
#include "app/VideoWorkspace.h"
#include "widgets/TimelineController.h"
#include "widgets/VtkSceneWidget.h"

#include <QApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <set>

namespace inertialab {
namespace {

double quantile(std::vector<double> v, double q)
{
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

} // namespace

PlaybackBenchmark::PlaybackBenchmark(MainWindow* window, double seconds)
    : QObject(window)
    , window_(window)
    , seconds_(std::max(1.0, seconds))
{
    connect(window_, &MainWindow::sessionFailed, this, &PlaybackBenchmark::fail);
    connect(window_->poseWorkspace(), &PoseWorkspace::poseSettled, this, [this] {
        disconnect(window_, nullptr, this, nullptr);
        if (window_->poseWorkspace()->pose() == nullptr) {
            fail(QStringLiteral("the body could not be computed"));
            return;
        }
        clock_.start();
        waitForVideos();
    });
}

void PlaybackBenchmark::fail(const QString& message)
{
    std::fprintf(stderr, "inertialab: %s\n", message.toLocal8Bit().constData());
    QApplication::exit(1);
}

void PlaybackBenchmark::waitForVideos()
{
    VideoPanel* panel = window_->videoWorkspace()->panel();
    if (!panel->isSettled() && clock_.elapsed() < 20000) {
        QTimer::singleShot(20, this, &PlaybackBenchmark::waitForVideos);
        return;
    }
    play();
}

void PlaybackBenchmark::play()
{
    VideoPanel* panel = window_->videoWorkspace()->panel();
    TimelineController* t = window_->timeline();
    wanted_.assign(static_cast<std::size_t>(panel->cameraCount()), {});
    painted_.assign(static_cast<std::size_t>(panel->cameraCount()), {});
    connect(panel, &VideoPanel::frameShown, this, [this](int camera, qint64 index) {
        painted_[static_cast<std::size_t>(camera)].push_back(index);
    });
    auto last = std::make_shared<QElapsedTimer>();
    connect(t, &TimelineController::cursorChanged, this, [this, panel, last] {
        if (last->isValid()) {
            tickMs_.push_back(static_cast<double>(last->nsecsElapsed()) / 1e6);
        }
        last->start();
        for (int c = 0; c < panel->cameraCount(); ++c) {
            if (const auto f = panel->wantedFrame(c)) {
                wanted_[static_cast<std::size_t>(c)].push_back(static_cast<qint64>(*f));
            }
        }
    });
    t->setSpeed(1.0);
    t->setCursor(std::min(t->range().begin + 10 * kNanosPerSecond, t->range().end));
    rendersBefore_ = window_->sceneView()->renderCount();
    t->play();
    QTimer::singleShot(static_cast<int>(seconds_ * 1000.0), this, &PlaybackBenchmark::report);
}

void PlaybackBenchmark::report()
{
    window_->timeline()->pause();
    VideoPanel* panel = window_->videoWorkspace()->panel();
    QJsonArray cameras;
    for (int c = 0; c < panel->cameraCount(); ++c) {
        // Every frame from the first the cursor asked for to the last: at 1x the cursor
        // passes them all, even one that fell between two ticks.
        const auto& wanted = wanted_[static_cast<std::size_t>(c)];
        const std::set<qint64> painted(painted_[static_cast<std::size_t>(c)].begin(),
                                       painted_[static_cast<std::size_t>(c)].end());
        std::set<qint64> passed;
        if (!wanted.empty()) {
            const auto [lo, hi] = std::minmax_element(wanted.begin(), wanted.end());
            for (qint64 f = *lo; f <= *hi; ++f) {
                passed.insert(f);
            }
        }
        std::size_t dropped = 0;
        for (qint64 f : passed) {
            dropped += painted.count(f) == 0 ? 1 : 0;
        }
        const auto& decode = panel->statistics(c).decodeMs;
        cameras.append(QJsonObject{{"frames_passed", static_cast<qint64>(passed.size())},
                                   {"frames_painted", static_cast<qint64>(painted.size())},
                                   {"frames_dropped", static_cast<qint64>(dropped)},
                                   {"decode_p50_ms", quantile(decode, 0.5)},
                                   {"decode_p95_ms", quantile(decode, 0.95)}});
    }
    const QJsonObject out{
        {"session", window_->windowTitle()},
        {"seconds", seconds_},
        {"ticks", static_cast<qint64>(tickMs_.size())},
        {"tick_p50_ms", quantile(tickMs_, 0.5)},
        {"tick_p95_ms", quantile(tickMs_, 0.95)},
        {"tick_max_ms", quantile(tickMs_, 1.0)},
        {"avatar_fps",
         static_cast<double>(window_->sceneView()->renderCount() - rendersBefore_) / seconds_},
        {"avatar_render_ms", window_->sceneView()->lastRenderMs()},
        {"cameras", cameras}};
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
    std::fflush(stdout);
    QApplication::exit(0);
}

} // namespace inertialab
