#pragma once

#include "app/SessionDocument.h"
#include "core/analysis/SessionOrientationEvaluation.h"

#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <atomic>
#include <memory>
#include <vector>

class QLabel;
class QTableWidget;

namespace inertialab {

class WorkbenchDocument;

/// The Estimators dock: each of the principal estimators (EstimatorRegistry::ids()) scored per
/// node and on average, side by side, so a researcher sees how they differ in numbers. The
/// score is BROAD's inclination error of the estimator's own node orientations (not what the
/// body step makes of them), RMS over the session: against the simulator's ground truth when
/// the session has it (the figures of `inertialab-cli benchmark sessions`), else against the
/// estimator the avatar shows. Computed off the GUI thread through the session's result cache,
/// and only while the dock is shown (it would slow the first pose down otherwise).
class EstimatorScores : public QWidget {
    Q_OBJECT
public:
    EstimatorScores(WorkbenchDocument* document, QWidget* parent = nullptr);
    ~EstimatorScores() override;

    /// The estimator the avatar shows: marked in the table, and the reference without truth.
    void setShown(const QString& id);
    QTableWidget* table() const { return table_; }
    QLabel* caption() const { return caption_; }
    /// No computation running or waiting.
    bool isSettled() const { return !busy_ && !stale_; }

signals:
    /// The table shows the newest scores (or the caption why there are none).
    void settled();

protected:
    void showEvent(QShowEvent* event) override;

private:
    struct Outcome {
        std::vector<std::vector<NodeOrientationScore>> scores; ///< per estimator, per node
        bool againstTruth = false;
        QString error;
        int generation = 0;
    };
    void onOpened();
    void refresh();
    void start();
    void onFinished();
    void show(const Outcome& outcome);

    WorkbenchDocument* document_;
    QLabel* caption_;
    QTableWidget* table_;
    QFutureWatcher<Outcome> watcher_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    std::vector<std::string> ids_;
    QString shown_ = QStringLiteral("smoother");
    int generation_ = 0;
    bool busy_ = false;  ///< from launching a run to handling its end
    bool stale_ = false; ///< the table is not of the document and shown estimator now
};

} // namespace inertialab
