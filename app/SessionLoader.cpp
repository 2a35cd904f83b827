#include "app/SessionLoader.h"

#include "core/Error.h"

#include <QtConcurrent/QtConcurrentRun>

namespace inertialab {

SessionLoader::SessionLoader(QObject* parent)
    : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, [this] {
        const Outcome outcome = watcher_.result();
        const bool stopped = outcome.cancelled || (cancel_ && cancel_->load());
        cancel_.reset();
        // A cancel the user asked for wins even when it came after the last check the worker
        // made (while synchronizing, or with the result already queued): the window said
        // "cancelling", so no session may appear.
        if (stopped) {
            emit cancelled(folder_);
        } else if (outcome.document) {
            emit loaded(outcome.document, folder_);
        } else {
            emit failed(outcome.error, folder_);
        }
    });
}

SessionLoader::~SessionLoader()
{
    // Nobody may hear from a load that outlives its window: waiting can run a load that had
    // not started yet right here, on this thread, while the window is being destroyed.
    disconnect(this, nullptr, nullptr, nullptr);
    watcher_.disconnect();
    cancel();
    watcher_.waitForFinished();
}

void SessionLoader::cancel()
{
    if (cancel_) {
        cancel_->store(true);
    }
}

bool SessionLoader::isRunning() const
{
    // Until the outcome is delivered: the worker may be done while its result is queued.
    return cancel_ != nullptr;
}

void SessionLoader::load(const QString& folder)
{
    if (isRunning()) {
        return;
    }
    folder_ = folder;
    const std::filesystem::path path = folder.toStdString();
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancel = cancel_;
    const bool diskCache = diskCache_;
    watcher_.setFuture(QtConcurrent::run([this, path, cancel, diskCache]() -> Outcome {
        try {
            auto onProgress = [this](std::size_t done, std::size_t total) {
                QMetaObject::invokeMethod(
                    this,
                    [this, done, total] {
                        emit progress(static_cast<int>(done), static_cast<int>(total));
                    },
                    Qt::QueuedConnection);
            };
            // Opening writes nothing: the sync report stays in memory for the report dialog
            // (`inertialab-cli sync` keeps it in processing/sync.json).
            return {std::make_shared<const SessionDocument>(ProcessedSession::open(
                        path, SyncParams{}, onProgress, cancel.get(), diskCache)),
                    {}};
        } catch (const SessionDocument::Cancelled&) {
            return {nullptr, {}, true};
        } catch (const std::exception& e) {
            return {nullptr, QString::fromStdString(e.what())};
        }
    }));
}

} // namespace inertialab
