#pragma once

#include "app/SessionDocument.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace inertialab {

/// Loads a session on a worker thread so the window stays responsive; reports progress per
/// node and ends with loaded() or failed() carrying the error sentence.
class SessionLoader : public QObject {
    Q_OBJECT
public:
    explicit SessionLoader(QObject* parent = nullptr);
    /// Waits for a load still running: its worker reports progress through this object.
    ~SessionLoader() override;
    /// From load() until its outcome (loaded, failed or cancelled) has been emitted.
    bool isRunning() const;
    /// For the loads that follow: false keeps the sessions' computed results in memory only.
    void setDiskCache(bool on) { diskCache_ = on; }

public slots:
    void load(const QString& folder);
    /// Stops the load at its next check; cancelled() follows, whatever the worker returns.
    void cancel();

signals:
    void progress(int done, int total);
    void cancelled(const QString& folder);
    void loaded(std::shared_ptr<const inertialab::SessionDocument> document, const QString& folder);
    void failed(const QString& message, const QString& folder);

private:
    struct Outcome {
        std::shared_ptr<const SessionDocument> document;
        QString error;
        bool cancelled = false;
    };
    QFutureWatcher<Outcome> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    QString folder_;
    bool diskCache_ = true;
};

} // namespace inertialab
