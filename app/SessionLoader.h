#pragma once

#include "app/SessionDocument.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>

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
    bool isRunning() const;

public slots:
    void load(const QString& folder);

signals:
    void progress(int done, int total);
    void loaded(std::shared_ptr<const inertialab::SessionDocument> document, const QString& folder);
    void failed(const QString& message, const QString& folder);

private:
    struct Outcome {
        std::shared_ptr<const SessionDocument> document;
        QString error;
    };
    QFutureWatcher<Outcome> watcher_;
    QString folder_;
};

} // namespace inertialab
