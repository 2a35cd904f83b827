#include "app/ComparisonJob.h"

#include "core/Error.h"
#include "core/analysis/TruthAlignedSession.h"

#include <QtConcurrent/QtConcurrentRun>

namespace inertialab {

ComparisonJob::ComparisonJob(QObject* parent)
    : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, [this] {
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
    watcher_.waitForFinished();
}

void ComparisonJob::stop()
{
    pending_.reset();
    ++generation_;
}

void ComparisonJob::start(std::shared_ptr<const SessionDocument> document, const QString& what,
                          const SessionPoseOptions& options)
{
    ++generation_;
    const Request r{std::move(document), what, options};
    if (watcher_.isRunning()) {
        pending_ = r; // one at a time: the running one's result will be ignored
        return;
    }
    launch(r);
}

void ComparisonJob::launch(const Request& r)
{
    const int generation = generation_;
    const auto document = r.document;
    const QString what = r.what;
    const SessionPoseOptions options = r.options;
    watcher_.setFuture(QtConcurrent::run([document, what, options, generation]() {
        Outcome out;
        out.what = what;
        out.generation = generation;
        try {
            auto track = std::make_shared<Track>();
            if (what == "truth") {
                const TruthAlignedSession a = TruthAlignedSession::open(document->session.folder());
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
                SessionPose p =
                    SessionPose::run(*document->synced, document->session.manifest(), o);
                *track = std::move(p.pose.poses);
            }
            out.track = std::move(track);
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
}

} // namespace inertialab
