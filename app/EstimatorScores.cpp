#include "app/EstimatorScores.h"

#include "app/WorkbenchDocument.h"
#include "core/Error.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/simulate/GroundTruth.h"

#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {

const EstimatorRegistry::Choice* choiceOf(const std::string& id)
{
    static const std::vector<EstimatorRegistry::Choice> all = EstimatorRegistry::choices();
    for (const EstimatorRegistry::Choice& c : all) {
        if (c.id == id) {
            return &c;
        }
    }
    return nullptr;
}

} // namespace

EstimatorScores::EstimatorScores(WorkbenchDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , caption_(new QLabel(this))
    , table_(new QTableWidget(this))
{
    // The principal estimators, in the menu's order (the most accurate first).
    const std::vector<std::string> principal = EstimatorRegistry::ids();
    for (const EstimatorRegistry::Choice& c : EstimatorRegistry::choices()) {
        if (std::find(principal.begin(), principal.end(), c.id) != principal.end()) {
            ids_.push_back(c.id);
        }
    }
    setObjectName("estimatorScores");
    table_->setObjectName("estimatorScoresTable");
    caption_->setWordWrap(true);
    caption_->setText(tr("Open a session to compare the estimators."));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(caption_);
    layout->addWidget(table_, 1);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table_->setColumnCount(static_cast<int>(ids_.size()));
    for (int c = 0; c < static_cast<int>(ids_.size()); ++c) {
        const EstimatorRegistry::Choice* choice = choiceOf(ids_[static_cast<std::size_t>(c)]);
        auto* header = new QTableWidgetItem(QString::fromStdString(choice->label));
        header->setToolTip(QString::fromStdString(choice->description));
        table_->setHorizontalHeaderItem(c, header);
    }
    connect(document_, &WorkbenchDocument::opened, this, &EstimatorScores::onOpened);
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &EstimatorScores::onFinished);
}

EstimatorScores::~EstimatorScores()
{
    if (cancel_) {
        cancel_->store(true);
    }
    watcher_.waitForFinished();
}

void EstimatorScores::onOpened()
{
    table_->setRowCount(0);
    refresh();
}

void EstimatorScores::setShown(const QString& id)
{
    if (id == shown_) {
        return;
    }
    shown_ = id;
    refresh();
}

void EstimatorScores::showEvent(QShowEvent* event)
{
    QWidget::showEvent(event);
    if (stale_) {
        start();
    }
}

void EstimatorScores::refresh()
{
    stale_ = true;
    if (busy_) {
        cancel_->store(true); // its result is of what was asked before
    }
    if (isVisible()) {
        start();
    }
}

void EstimatorScores::start()
{
    const std::shared_ptr<const SessionDocument> document = document_->processed();
    if (!document) {
        return;
    }
    if (busy_) {
        cancel_->store(true); // onFinished() starts again with what is asked now
        stale_ = true;
        return;
    }
    stale_ = false;
    busy_ = true;
    caption_->setText(tr("Computing every estimator's score..."));
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    const auto cancel = cancel_;
    const int generation = ++generation_;
    const std::vector<std::string> ids = ids_;
    const std::string shown = shown_.toStdString();
    SessionPoseOptions options = document_->settings().poseOptions();
    options.orientation.cancel = cancel.get();
    watcher_.setFuture(QtConcurrent::run([document, ids, shown, options, generation, cancel]() {
        Outcome out;
        out.generation = generation;
        if (cancel->load()) {
            return out; // replaced before it began (or the window closes)
        }
        try {
            std::vector<std::vector<Eigen::Quaterniond>> reference;
            if (GroundTruth::existsIn(document->session.folder())) {
                for (auto& n : SessionOrientationEvaluation::prepare(*document).nodes) {
                    reference.push_back(std::move(n.truth));
                }
                out.againstTruth = true;
                if (cancel->load()) {
                    return out;
                }
            } else {
                SessionPoseOptions o = options;
                o.estimator = shown;
                reference = document->pose(o)->orientations;
            }
            const auto& nodes = document->session.nodes();
            for (const std::string& id : ids) {
                SessionPoseOptions o = options;
                o.estimator = id;
                const std::shared_ptr<const SessionPose> pose = document->pose(o);
                std::vector<NodeOrientationScore> scores;
                for (std::size_t k = 0; k < nodes.size() && k < reference.size(); ++k) {
                    scores.push_back(SessionOrientationEvaluation::scoreTrack(
                        nodes[k].entry.id, nodes[k].entry.location, pose->orientations[k],
                        reference[k]));
                }
                out.scores.push_back(std::move(scores));
            }
        } catch (const std::exception& e) {
            out.error = QString::fromStdString(e.what());
        } catch (...) {
            out.error = tr("cancelled"); // a newer run replaces it
        }
        return out;
    }));
}

void EstimatorScores::onFinished()
{
    busy_ = false;
    const Outcome out = watcher_.result();
    if (stale_) {
        // Asked again while this one ran (another session or estimator): now if shown, else
        // when the dock is shown next.
        if (isVisible()) {
            start();
        }
        return;
    }
    if (out.generation == generation_) {
        show(out);
        emit settled();
    }
}

void EstimatorScores::show(const Outcome& out)
{
    if (!out.error.isEmpty()) {
        caption_->setText(tr("No scores: %1").arg(out.error));
        table_->setRowCount(0);
        return;
    }
    const EstimatorRegistry::Choice* shown = choiceOf(shown_.toStdString());
    const QString label = shown != nullptr ? QString::fromStdString(shown->label) : shown_;
    caption_->setText(
        out.againstTruth
            ? tr("How far each node's tilt from the vertical is off, against the simulator's "
                 "ground truth (inclination error, RMS over the session, degrees; lower is "
                 "better). Each estimator's own node orientations, before the body model.")
            : tr("How far each estimator's node tilt is from %1's, the one shown (inclination "
                 "difference, RMS over the session, degrees). Without ground truth no "
                 "estimator can be called right; large differences show where they disagree.")
                  .arg(label));
    const auto& nodes = document_->processed()->session.nodes();
    table_->setRowCount(static_cast<int>(nodes.size()) + 1);
    QStringList rows;
    for (const SessionNode& n : nodes) {
        rows << tr("node %1, %2")
                    .arg(n.entry.id)
                    .arg(QString::fromStdString(toLabel(n.entry.location)));
    }
    rows << tr("mean");
    table_->setVerticalHeaderLabels(rows);
    std::size_t best = 0;
    std::vector<double> means;
    for (std::size_t c = 0; c < out.scores.size(); ++c) {
        double sum = 0;
        for (std::size_t r = 0; r < out.scores[c].size(); ++r) {
            const double v = out.scores[c][r].inclinationRmseDeg;
            sum += v;
            auto* item = new QTableWidgetItem(QString::number(v, 'f', 2));
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            item->setToolTip(tr("%1 deg RMS, %2 deg at most, over %3 samples")
                                 .arg(v, 0, 'f', 2)
                                 .arg(out.scores[c][r].inclinationMaxDeg, 0, 'f', 1)
                                 .arg(out.scores[c][r].samples));
            table_->setItem(static_cast<int>(r), static_cast<int>(c), item);
        }
        means.push_back(out.scores[c].empty() ? 0.0
                                              : sum / static_cast<double>(out.scores[c].size()));
        best = means[c] < means[best] ? c : best;
    }
    for (std::size_t c = 0; c < means.size(); ++c) {
        auto* item = new QTableWidgetItem(QString::number(means[c], 'f', 2));
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        QFont bold = item->font();
        bold.setBold(true);
        item->setFont(bold);
        table_->setItem(static_cast<int>(nodes.size()), static_cast<int>(c), item);
        QTableWidgetItem* header = table_->horizontalHeaderItem(static_cast<int>(c));
        QFont f = header->font();
        f.setBold(ids_[c] == shown_.toStdString());
        header->setFont(f);
    }
    if (out.againstTruth && !means.empty()) {
        table_->item(static_cast<int>(nodes.size()), static_cast<int>(best))
            ->setBackground(QColor(200, 235, 200)); // the most accurate here
    }
}

} // namespace inertialab
