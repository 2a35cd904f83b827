#pragma once

#include "app/SessionDocument.h"
#include "core/body/BodyPose.h"
#include "core/body/SessionPose.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

namespace inertialab {

/// The comparison body, on a worker thread: the session through a second estimator, or the
/// simulator's ground truth (segment orientations per synchronized sample). Only the newest
/// request's outcome is reported.
class ComparisonJob : public QObject {
    Q_OBJECT
public:
    using Track = std::vector<BodyPose>;

    explicit ComparisonJob(QObject* parent = nullptr);
    ~ComparisonJob() override;

    /// `what`: "truth", or an estimator id (with `options` for the rest of the body step).
    void start(std::shared_ptr<const SessionDocument> document, const QString& what,
               const SessionPoseOptions& options);
    /// Forgets any request still running.
    void stop();
    bool isRunning() const { return busy_; }

signals:
    void finished(std::shared_ptr<const inertialab::ComparisonJob::Track> track,
                  const QString& what);
    void failed(const QString& message);

private:
    struct Outcome {
        std::shared_ptr<const Track> track;
        QString error;
        QString what;
        int generation = 0;
    };
    struct Request {
        std::shared_ptr<const SessionDocument> document;
        QString what;
        SessionPoseOptions options;
        int generation = 0;
    };
    void launch(const Request& r);

    QFutureWatcher<Outcome> watcher_;
    bool busy_ = false; ///< from launch to handling the end on this thread
    std::shared_ptr<std::atomic<bool>> cancel_;
    int generation_ = 0;
    std::optional<Request> pending_; ///< asked for while another ran; started when it ends
};

} // namespace inertialab
