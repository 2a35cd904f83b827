#include "app/SessionLoader.h"

#include "core/Error.h"

#include <QtConcurrent/QtConcurrentRun>

namespace inertialab {

SessionLoader::SessionLoader(QObject* parent)
    : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, [this] {
        const Outcome outcome = watcher_.result();
        if (outcome.cancelled) {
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
    return watcher_.isRunning();
}

void SessionLoader::load(const QString& folder)
{
    if (watcher_.isRunning()) {
        return;
    }
    folder_ = folder;
    const std::filesystem::path path = folder.toStdString();
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancel = cancel_;
    watcher_.setFuture(QtConcurrent::run([this, path, cancel]() -> Outcome {
        try {
            auto onProgress = [this](std::size_t done, std::size_t total) {
                QMetaObject::invokeMethod(
                    this,
                    [this, done, total] {
                        emit progress(static_cast<int>(done), static_cast<int>(total));
                    },
                    Qt::QueuedConnection);
            };
            return {openForWorkbench(path, onProgress, cancel.get()), {}};
        } catch (const SessionDocument::Cancelled&) {
            return {nullptr, {}, true};
        } catch (const std::exception& e) {
            return {nullptr, QString::fromStdString(e.what())};
        }
    }));
}

} // namespace inertialab
