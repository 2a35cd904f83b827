#include "app/ComparisonJob.h"

#include "core/Error.h"
#include "core/analysis/TruthAlignedSession.h"

#include <QtConcurrent/QtConcurrentRun>

namespace inertialab {

ComparisonJob::ComparisonJob(QObject* parent)
    : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, [this] {
        busy_ = false;
        const Outcome out = watcher_.result();
        if (pending_) {
            const Request next = *pending_;
            pending_.reset();
            launch(next);
            return;
        }
        if (out.generation != generation_) {
            return; // superseded or stopped
        }
        if (out.track) {
            emit finished(out.track, out.what);
        } else {
            emit failed(out.error);
        }
    });
}

ComparisonJob::~ComparisonJob()
{
    watcher_.disconnect();
    if (cancel_) {
        cancel_->store(true);
    }
    watcher_.waitForFinished();
}

void ComparisonJob::stop()
{
    pending_.reset();
    ++generation_;
    if (cancel_) {
        cancel_->store(true); // a second estimator stops between nodes
    }
}

void ComparisonJob::start(std::shared_ptr<const SessionDocument> document, const QString& what,
                          const SessionPoseOptions& options)
{
    const Request r{std::move(document), what, options, ++generation_};
    if (busy_) {
        pending_ = r; // one at a time: the running one's result will be ignored
        if (cancel_) {
            cancel_->store(true);
        }
        return;
    }
    launch(r);
}

void ComparisonJob::launch(const Request& r)
{
    pending_.reset();
    busy_ = true;
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancel = cancel_;
    const int generation = r.generation;
    const auto document = r.document;
    const QString what = r.what;
    const SessionPoseOptions options = r.options;
    watcher_.setFuture(QtConcurrent::run([document, what, options, generation, cancel]() {
        Outcome out;
        out.what = what;
        out.generation = generation;
        try {
            auto track = std::make_shared<Track>();
            if (what == "truth") {
                const TruthAlignedSession a = TruthAlignedSession::of(*document);
                const std::size_t n = a.synced.nodes.empty() ? 0 : a.synced.nodes[0].stream.size();
                track->reserve(n);
                for (std::size_t i = 0; i < n; ++i) {
                    track->push_back(a.truthPoseAt(i));
                }
            } else {
                if (!document->synced) {
                    throw Error("the session is not synchronized: " + document->syncError);
                }
                SessionPoseOptions o = options;
                o.estimator = what.toStdString();
                o.orientation.cancel = cancel.get();
                *track = document->pose(o)->pose.poses;
            }
            out.track = std::move(track);
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
}

} // namespace inertialab
