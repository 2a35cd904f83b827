#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

namespace inertialab {

class MainWindow;

/// `inertialab --bench-scrub SESSION`: opens the session, waits for its body, then moves the
/// cursor in `steps` jumps across the whole session, each time rendering the 3D view (and
/// reading it back, as a QOpenGLWidget reaches the window) and painting the plots before the
/// next, and prints JSON: the time from
/// opening to the first frame drawn (`open_ms`) and the redraw time per step (`p50_ms`,
/// `p95_ms`, `max_ms`). Exits 0, or 1 when the session or its body could not be computed.
class ScrubBenchmark : public QObject {
    Q_OBJECT
public:
    ScrubBenchmark(MainWindow* window, int steps);

    /// Call right before MainWindow::openSession: open_ms counts from here.
    void start();

private:
    void run();
    void fail(const QString& message);

    MainWindow* window_;
    int steps_;
    QElapsedTimer sinceOpen_;
};

} // namespace inertialab
