#include "app/PoseJob.h"

#include "core/Error.h"

#include <QtConcurrent/QtConcurrentRun>

namespace inertialab {

PoseJob::PoseJob(QObject* parent)
    : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &PoseJob::onFinished);
}

PoseJob::~PoseJob()
{
    disconnect(this, nullptr, nullptr, nullptr);
    watcher_.disconnect();
    if (cancel_) {
        cancel_->store(true);
    }
    watcher_.waitForFinished();
}

bool PoseJob::isRunning() const
{
    return busy_ || queued_.has_value();
}

void PoseJob::start(std::shared_ptr<const SessionDocument> document,
                    const SessionPoseOptions& options)
{
    if (busy_) {
        // One run at a time: stop this one; the newest request starts when it has.
        cancel_->store(true);
        queued_ = Request{std::move(document), options};
        return;
    }
    if (!document || !document->synced) {
        emit failed(tr("The session is not synchronized, so its nodes cannot be put on one body "
                       "(%1)")
                        .arg(document ? QString::fromStdString(document->syncError) : QString()));
        return;
    }
    queued_.reset();
    busy_ = true;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const int generation = ++generation_;
    const auto cancel = cancel_;
    watcher_.setFuture(QtConcurrent::run([this, document, options, cancel, generation]() {
        Outcome out;
        out.generation = generation;
        out.options = options;
        try {
            SessionPoseOptions o = options;
            o.orientation.cancel = cancel.get();
            o.orientation.progress = [this](std::size_t done, std::size_t total) {
                QMetaObject::invokeMethod(
                    this,
                    [this, done, total] {
                        emit progress(static_cast<int>(done), static_cast<int>(total));
                    },
                    Qt::QueuedConnection);
            };
            out.pose = document->pose(o);
        } catch (const SessionOrientation::Cancelled&) {
            out.cancelled = true;
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
}

void PoseJob::cancel()
{
    queued_.reset();
    if (cancel_) {
        cancel_->store(true);
    }
}

void PoseJob::onFinished()
{
    busy_ = false;
    const Outcome out = watcher_.result();
    if (queued_) {
        Request next = std::move(*queued_);
        queued_.reset();
        start(std::move(next.document), next.options);
        return;
    }
    if (out.generation != generation_) {
        return;
    }
    if (out.cancelled) {
        emit cancelled();
    } else if (out.pose) {
        emit finished(out.pose, out.options);
    } else {
        emit failed(out.error);
    }
}

} // namespace inertialab
