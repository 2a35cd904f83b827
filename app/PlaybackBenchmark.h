#pragma once

#include <QElapsedTimer>
#include <QObject>

#include <vector>

namespace inertialab {

class MainWindow;

/// `inertialab --bench-play SESSION [--bench-seconds S]`: opens the session, waits for its body
/// and its videos, plays S seconds (20) at 1x from 10 s in, with the avatar, the plots and every
/// camera on screen, and prints JSON: per camera the video frames the cursor passed, those
/// painted and those dropped (passed but never painted), the decode times; and the playback
/// ticks' intervals on the GUI thread. Exits 0, or 1 when the session could not be opened.
class PlaybackBenchmark : public QObject {
    Q_OBJECT
public:
    PlaybackBenchmark(MainWindow* window, double seconds);

private:
    void waitForVideos();
    void play();
    void report();
    void fail(const QString& message);

    MainWindow* window_;
    double seconds_;
    QElapsedTimer clock_;
    std::vector<double> tickMs_;
    std::size_t rendersBefore_ = 0;
    /// Per camera: every frame index the cursor asked for, and those painted.
    std::vector<std::vector<qint64>> wanted_;
    std::vector<std::vector<qint64>> painted_;
};

} // namespace inertialab
