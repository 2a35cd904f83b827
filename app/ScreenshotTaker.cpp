#include "app/ScreenshotTaker.h"

#include "app/MainWindow.h"
#include "app/PoseWorkspace.h"
#include "app/VideoPanel.h"
#include "app/VideoWorkspace.h"
#include "widgets/TimelineController.h"

#include <QApplication>
#include <QImage>
#include <QTimer>

#include <cmath>
#include <cstdio>

namespace inertialab {
namespace {
constexpr int kSettleMs = 400; ///< lets docks lay out and the GL view paint at least once
}

ScreenshotTaker::ScreenshotTaker(MainWindow* window, QString file, bool waitForSession,
                                 std::optional<double> timeS)
    : QObject(window)
    , window_(window)
    , file_(std::move(file))
    , timeS_(timeS)
{
    if (waitForSession) {
        connect(window_, &MainWindow::sessionLoaded, this, [this] {
            if (window_->poseWorkspace()->isPoseSettled()) {
                settle();
            } else {
                connect(window_->poseWorkspace(), &PoseWorkspace::poseSettled, this,
                        &ScreenshotTaker::settle, Qt::SingleShotConnection);
            }
        });
        connect(window_, &MainWindow::sessionFailed, this, [this](const QString& message) {
            sessionFailed_ = true;
            std::fprintf(stderr, "inertialab: %s\n", message.toLocal8Bit().constData());
            QTimer::singleShot(kSettleMs, this, &ScreenshotTaker::capture);
        });
    } else {
        QTimer::singleShot(kSettleMs, this, &ScreenshotTaker::capture);
    }
}

void ScreenshotTaker::settle()
{
    if (timeS_) {
        TimelineController* t = window_->timeline();
        t->setCursor(t->range().begin + static_cast<TimeNs>(std::llround(*timeS_ * 1e9)));
    }
    QTimer::singleShot(kSettleMs, this, &ScreenshotTaker::capture);
}

void ScreenshotTaker::capture()
{
    // The videos decode on their own threads: give them up to 5 s to show the cursor's frame.
    if (!window_->videoWorkspace()->panel()->isSettled() && videoWaitMs_ < 5000) {
        videoWaitMs_ += 20;
        QTimer::singleShot(20, this, &ScreenshotTaker::capture);
        return;
    }
    const bool saved = window_->screenshot().save(file_, "PNG");
    // Says what was captured, for scripts and tests: the title names the open session.
    std::printf("%s: %s\n", file_.toLocal8Bit().constData(),
                window_->windowTitle().toLocal8Bit().constData());
    std::fflush(stdout);
    if (!saved) {
        std::fprintf(stderr, "inertialab: cannot write the screenshot %s\n",
                     file_.toLocal8Bit().constData());
    }
    QApplication::exit(saved && !sessionFailed_ ? 0 : 1);
}

} // namespace inertialab
