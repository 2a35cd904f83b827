#pragma once

#include "app/SessionDocument.h"
#include "core/body/SessionPose.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>

namespace inertialab {

/// The orientation and body steps (SessionPose) for an open session, on a worker thread:
/// progress per node, Cancel, and the result or the error sentence. Starting again while a run
/// is going cancels it; only the newest run's outcome is reported.
class PoseJob : public QObject {
    Q_OBJECT
public:
    explicit PoseJob(QObject* parent = nullptr);
    /// Cancels and waits for a run still going.
    ~PoseJob() override;

    bool isRunning() const;
    /// What the session's cache holds is not computed again (ProcessedSession::pose): after a
    /// mounting edit only the body step runs, and an estimator shown before comes back at once.
    void start(std::shared_ptr<const SessionDocument> document, const SessionPoseOptions& options);
    void cancel();

signals:
    void progress(int done, int total);
    /// `options`: what the pose was computed with (the estimator, root, corrections).
    void finished(std::shared_ptr<const inertialab::SessionPose> pose,
                  const inertialab::SessionPoseOptions& options);
    void failed(const QString& message);
    void cancelled();

private:
    struct Outcome {
        std::shared_ptr<const SessionPose> pose;
        QString error;
        bool cancelled = false;
        int generation = 0;
        SessionPoseOptions options;
    };
    void onFinished();

    QFutureWatcher<Outcome> watcher_;
    /// From launching a run to handling its end on this thread (the watcher stops running
    /// earlier, when the worker returns, before its finished signal is delivered).
    bool busy_ = false;
    std::shared_ptr<std::atomic<bool>> cancel_;
    int generation_ = 0;
    /// A run asked for while another was still stopping: started when that one ends.
    struct Request {
        std::shared_ptr<const SessionDocument> document;
        SessionPoseOptions options;
    };
    std::optional<Request> queued_;
};

} // namespace inertialab
