#pragma once

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QString>

#include <functional>

namespace inertialab {

class MainWindow;

/// `inertialab --bench-open SESSION`: how long the workbench takes to show a session's body,
/// printed as JSON (docs/cache.md). In order, through the window as a user opens it:
/// - `open_ms`: opening with nothing cached (results kept in memory only, the session's cache
///   folder neither read nor written) until the avatar's first frame is drawn;
/// - the session is opened once more with the disk cache, unmeasured, which writes the cache
///   if it was not there (the only thing the benchmark writes: processing/cache/);
/// - `open_warm_ms`: opened again, from the disk cache, until the body is computed, and
///   `first_frame_ms` until its first frame is drawn;
/// - `switch_cached_ms`: another estimator is shown, then the first again: the time from the
///   switch back to the frame drawn;
/// - `peak_rss_mb`: the process's peak resident memory.
/// Exits 0, or 1 when the session or its body could not be computed.
class OpenBenchmark : public QObject {
    Q_OBJECT
public:
    OpenBenchmark(MainWindow* window, QString session);

    /// Starts the first (cold) open.
    void start();

private:
    /// Opens the session and calls `then` once its body is shown.
    void open(bool diskCache, std::function<void()> then);
    /// Shows `estimator` and calls `then` once its body is shown.
    void show(const QString& estimator, std::function<void()> then);
    void whenPoseSettled(std::function<void()> then);
    double drawnMs();
    void finish();
    void fail(const QString& message);

    MainWindow* window_;
    QString session_;
    QElapsedTimer clock_;
    double loadedMs_ = 0.0;
    QJsonObject out_;
};

} // namespace inertialab
