#include "app/AnnotationWorkspace.h"

#include "app/AnnotationController.h"
#include "app/ClipExportDialog.h"
#include "app/WorkbenchDocument.h"
#include "core/Error.h"
#include "core/analysis/SessionNearFalls.h"
#include "core/annotate/AnnotationExport.h"
#include "core/annotate/AnnotationProposals.h"
#include "core/video/VideoSyncSettings.h"
#include "widgets/AnnotationEditDialog.h"
#include "widgets/AnnotationPanel.h"
#include "widgets/AnnotationTrack.h"
#include "widgets/NearFallReviewPanel.h"
#include "widgets/TimelineBar.h"
#include "widgets/TimelineController.h"

#include <QAction>
#include <QFileDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace inertialab {

AnnotationWorkspace::AnnotationWorkspace(QMainWindow* window, WorkbenchDocument* document,
                                         TimelineController* timeline, TimelineBar* bar)
    : QObject(window)
    , window_(window)
    , workbench_(document)
    , timeline_(timeline)
    , bar_(bar)
    , controller_(new AnnotationController(document->undoStack(), this))
    , track_(new AnnotationTrack(bar))
    , panel_(new AnnotationPanel(window))
    , review_(new NearFallReviewPanel(window))
{
    connect(document, &WorkbenchDocument::opened, this,
            [this, document] { setDocument(document->processed()); });
    bar->addTrack(track_);
    connect(bar, &TimelineBar::viewChanged, track_, &AnnotationTrack::setView);
    track_->setView(bar->view());
    connect(timeline_, &TimelineController::cursorChanged, track_, &AnnotationTrack::setCursorTime);

    AnnotationController* c = controller_;
    connect(c, &AnnotationController::changed, this, &AnnotationWorkspace::refresh);
    connect(c, &AnnotationController::currentChanged, this, &AnnotationWorkspace::refresh);
    connect(c, &AnnotationController::selectionChanged, this, [this](const QString& id) {
        track_->setSelected(id.toStdString());
        panel_->setSelected(id.toStdString());
        review_->setSelected(id.toStdString());
    });
    connect(c, &AnnotationController::markInChanged, this,
            [this] { track_->setMarkIn(controller_->markIn()); });
    connect(c, &AnnotationController::message, this, [this](const QString& text) {
        panel_->setStatus(text);
        window_->statusBar()->showMessage(text, 8000);
    });
    connect(c, &AnnotationController::saved, this,
            [this](const QString& file) { panel_->setStatus(tr("Saved to %1").arg(file)); });

    connect(track_, &AnnotationTrack::selectRequested, this,
            [c](const QString& id) { c->select(id.toStdString()); });
    connect(track_, &AnnotationTrack::seekRequested, timeline_, &TimelineController::setCursor);
    // What the mouse draws lands on samples: an annotation begins and ends where data is.
    connect(track_, &AnnotationTrack::createRequested, this,
            [this, c](const QString& tier, TimeRange range) {
                c->create(tier.toStdString(),
                          {timeline_->onGrid(range.begin), timeline_->onGrid(range.end)});
            });
    connect(track_, &AnnotationTrack::timesRequested, this,
            [this, c](const QString& id, TimeRange range) {
                // Moved as a whole, it stays on the timeline with its length.
                const TimeRange all = timeline_->range();
                const TimeNs length = std::min(range.duration(), all.duration());
                const TimeNs begin = std::clamp(range.begin, all.begin, all.end - length);
                const Annotation* a = c->set().find(id.toStdString());
                const bool moved = a != nullptr && a->end - a->begin == length;
                const TimeNs from = std::min(timeline_->onGrid(begin), all.end - length);
                // A move keeps the length to the ns; a resize puts both edges on samples.
                c->setTimes(id.toStdString(),
                            {from, moved ? from + length : timeline_->onGrid(begin + length)});
            });
    connect(track_, &AnnotationTrack::editRequested, this, &AnnotationWorkspace::edit);

    connect(panel_, &AnnotationPanel::currentTierChosen, this,
            [c](const QString& t) { c->setCurrentTier(t.toStdString()); });
    connect(panel_, &AnnotationPanel::currentLabelChosen, this,
            [c](const QString& l) { c->setCurrentLabel(l.toStdString()); });
    connect(panel_, &AnnotationPanel::newTierRequested, this,
            [c](const QString& name) { c->addTier(name.toStdString()); });
    connect(panel_, &AnnotationPanel::authorChanged, c, &AnnotationController::setAuthor);
    connect(panel_, &AnnotationPanel::filterChanged, this,
            [this, c](const AnnotationFilter& filter) {
                track_->setFilter(filter);
                // Del and F2 act on the selection: never on one the filter hides.
                const Annotation* a = c->set().find(c->selected());
                if (a != nullptr && !filter.accepts(*a)) {
                    c->select({});
                }
            });
    connect(panel_, &AnnotationPanel::selectRequested, this, [this, c](const QString& id) {
        c->select(id.toStdString());
        if (const Annotation* a = c->set().find(id.toStdString())) {
            timeline_->setCursor(a->begin);
        }
    });
    connect(panel_, &AnnotationPanel::editRequested, this, &AnnotationWorkspace::edit);
    connect(panel_, &AnnotationPanel::deleteRequested, this,
            [c](const QString& id) { c->remove(id.toStdString()); });
    connect(panel_, &AnnotationPanel::previousRequested, this, [this] { jump(false); });
    connect(panel_, &AnnotationPanel::nextRequested, this, [this] { jump(true); });
    connect(panel_, &AnnotationPanel::proposeRepetitionsRequested, this,
            &AnnotationWorkspace::proposeRepetitions);
    connect(panel_, &AnnotationPanel::acceptRepetitionsRequested, this,
            [c] { c->moveTier(AnnotationProposals::kRepetitionTier, "ADL"); });
    connect(panel_, &AnnotationPanel::exportRequested, this, [this] { exportClip(); });
    connect(panel_, &AnnotationPanel::exportFileRequested, this, [this] {
        if (!document_) {
            return;
        }
        const QString file = QFileDialog::getSaveFileName(
            window_, tr("Export annotations"),
            QString::fromStdString((document_->session.folder() / "annotations.eaf").string()),
            tr("ELAN (*.eaf);;CSV (*.csv);;InertiaLab (*.json)"));
        if (!file.isEmpty()) {
            exportTo(file);
        }
    });
    connect(panel_, &AnnotationPanel::importRequested, this, [this, c] {
        const QString file = QFileDialog::getOpenFileName(
            window_, tr("Import annotations"), {},
            tr("Annotations (*.eaf *.csv *.json);;ELAN (*.eaf);;CSV (*.csv);;InertiaLab (*.json)"));
        if (!file.isEmpty() && c->import(file.toStdString())) {
            panel_->setStatus(tr("Imported %1").arg(file));
        }
    });

    connect(review_, &NearFallReviewPanel::findRequested, this,
            &AnnotationWorkspace::findNearFalls);
    connect(review_, &NearFallReviewPanel::selectRequested, this, [this, c](const QString& id) {
        c->select(id.toStdString());
        if (const Annotation* a = c->set().find(id.toStdString())) {
            timeline_->setCursor(a->begin);
        }
    });
    connect(review_, &NearFallReviewPanel::acceptRequested, this,
            [this](const QString& id) { decide(id, true); });
    connect(review_, &NearFallReviewPanel::rejectRequested, this,
            [this](const QString& id) { decide(id, false); });
    connect(review_, &NearFallReviewPanel::editRequested, this, &AnnotationWorkspace::edit);
    connect(&watcher_, &QFutureWatcher<Proposed>::finished, this,
            &AnnotationWorkspace::onProposals);

    addAction(tr("Mark in"), "actionMarkIn", QKeySequence(Qt::Key_I),
              [this] { controller_->setMarkIn(timeline_->cursor()); });
    addAction(tr("Mark out (annotate from the in point)"), "actionMarkOut", QKeySequence(Qt::Key_O),
              [this] { controller_->markOut(timeline_->cursor()); });
    addAction(tr("Next annotation"), "actionNextAnnotation", QKeySequence(Qt::ALT | Qt::Key_Right),
              [this] { jump(true); });
    addAction(tr("Previous annotation"), "actionPreviousAnnotation",
              QKeySequence(Qt::ALT | Qt::Key_Left), [this] { jump(false); });
    addAction(tr("Edit annotation..."), "actionEditAnnotation", QKeySequence(Qt::Key_F2), [this] {
        if (!controller_->selected().empty()) {
            edit(QString::fromStdString(controller_->selected()));
        }
    });
    addAction(tr("Delete annotation"), "actionDeleteAnnotation", QKeySequence(Qt::Key_Delete),
              [this] {
                  if (!controller_->selected().empty()) {
                      controller_->remove(controller_->selected());
                  }
              });
    addAction(tr("Export clip..."), "actionExportClip", QKeySequence(Qt::CTRL | Qt::Key_E),
              [this] { exportClip(); });
    addAction(tr("Clear the in point and selection"), "actionClearMark",
              QKeySequence(Qt::Key_Escape), [this] {
                  controller_->setMarkIn(std::nullopt);
                  controller_->select({});
              });
    panel_->setAuthor(controller_->author());
    refresh();
}

AnnotationWorkspace::~AnnotationWorkspace()
{
    watcher_.waitForFinished();
    // Saves what is pending while the panels it reports to may already be gone.
    controller_->disconnect(this);
    track_->setAnnotations(nullptr);
    panel_->setAnnotations(nullptr, {}, {});
    review_->setAnnotations(nullptr);
    if (controller_->hasPendingSave()) {
        controller_->saveNow();
    }
}

void AnnotationWorkspace::addAction(const QString& text, const char* name, const QKeySequence& key,
                                    const std::function<void()>& slot)
{
    auto* a = new QAction(text, window_);
    a->setObjectName(name);
    a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    window_->addAction(a);
    actions_.push_back(a);
}

void AnnotationWorkspace::setDocument(std::shared_ptr<const SessionDocument> document)
{
    // A proposal still running for the old session is dropped when it ends (onProposals); a
    // clip dialog for it goes, and so does an edit dialog (its ids mean nothing in the next
    // session: "a3" there is another annotation).
    delete clipDialog_;
    if (editDialog_) {
        editDialog_->reject();
    }
    document_ = std::move(document);
    panel_->setFilter({});
    track_->setFilter({});
    if (!document_) {
        controller_->close();
        return;
    }
    const QString problem = controller_->open(document_->session.folder(),
                                              document_->session.manifest().annotationsFile);
    panel_->setStatus(problem.isEmpty()
                          ? tr("%1 annotations, saved in %2")
                                .arg(controller_->set().annotations().size())
                                .arg(QString::fromStdString(controller_->file().string()))
                          : tr("The annotations could not be read: %1").arg(problem));
    if (!problem.isEmpty()) {
        // Not modal: batch modes (--screenshot) must not wait for a click.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("Annotations not read"),
                                    tr("%1\n\nThe session opens without them; the file is kept "
                                       "aside (renamed) before annotations are saved.")
                                        .arg(problem),
                                    QMessageBox::Ok, window_);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
    review_->setStatus(document_->synced ? tr("Find candidates to review them here.")
                                         : tr("Near-fall candidates need the session "
                                              "synchronized: %1")
                                               .arg(QString::fromStdString(document_->syncError)));
}

void AnnotationWorkspace::decide(const QString& id, bool accept)
{
    // The candidate after this one (else the one before) is the next to review.
    const std::string decided = id.toStdString();
    std::vector<const Annotation*> candidates;
    for (const Annotation& a : controller_->set().annotations()) {
        if (a.tier == AnnotationProposals::kNearFallTier) {
            candidates.push_back(&a);
        }
    }
    const auto at = std::find_if(candidates.begin(), candidates.end(),
                                 [&](const Annotation* a) { return a->id == decided; });
    std::string next;
    if (at != candidates.end()) {
        next = at + 1 != candidates.end() ? (*(at + 1))->id
               : at != candidates.begin() ? (*(at - 1))->id
                                          : std::string();
    }
    if (!(accept ? controller_->accept(decided) : controller_->reject(decided))) {
        return;
    }
    const auto left = static_cast<int>(candidates.size()) - 1;
    review_->setStatus(left > 1    ? tr("%1 near-fall candidates left to review.").arg(left)
                       : left == 1 ? tr("1 near-fall candidate left to review.")
                                   : tr("Every candidate is reviewed."));
    if (const Annotation* a = controller_->set().find(next)) {
        controller_->select(next);
        timeline_->setCursor(a->begin);
    }
}

bool AnnotationWorkspace::exportTo(const QString& file)
{
    if (!document_) {
        return false;
    }
    try {
        // The videos at the offsets the window shows, saved or not.
        const auto videos = VideoSyncSettings{workbench_->settings().videoOffsets}.appliedTo(
            document_->session.manifest().videos);
        AnnotationExport::write(controller_->set(), file.toStdString(), document_->session, videos,
                                document_->sync ? document_->sync->commonBeginTime() : 0);
    } catch (const Error& e) {
        panel_->setStatus(tr("Not exported: %1").arg(e.what()));
        return false;
    }
    panel_->setStatus(
        tr("Exported %1 annotations to %2").arg(controller_->set().annotations().size()).arg(file));
    return true;
}

bool AnnotationWorkspace::flush()
{
    return controller_->saveNow();
}

void AnnotationWorkspace::refresh()
{
    const AnnotationSet* set = controller_->isOpen() ? &controller_->set() : nullptr;
    track_->setCurrentTier(controller_->currentTier());
    track_->setAnnotations(set);
    panel_->setAnnotations(set, controller_->currentTier(), controller_->currentLabel());
    review_->setAnnotations(set);
    const std::string id = controller_->selected();
    track_->setSelected(id);
    panel_->setSelected(id);
    review_->setSelected(id);
    review_->findButton()->setEnabled(set != nullptr && document_ && document_->synced &&
                                      !watcher_.isRunning());
}

void AnnotationWorkspace::edit(const QString& id)
{
    const Annotation* a = controller_->set().find(id.toStdString());
    if (a == nullptr) {
        return;
    }
    controller_->select(a->id);
    const std::shared_ptr<const SessionDocument> editing = document_;
    AnnotationEditDialog dialog(*a, controller_->set(), timeline_->range(), window_);
    editDialog_ = &dialog;
    const bool accepted = dialog.exec() == QDialog::Accepted;
    editDialog_ = nullptr;
    if (accepted && document_ == editing) {
        controller_->replace(dialog.result());
    }
}

void AnnotationWorkspace::jump(bool forward)
{
    const std::vector<const Annotation*> shown = controller_->set().matching(track_->filter());
    const TimeNs t = timeline_->cursor();
    // From the selection when the cursor is at it, so that annotations beginning together
    // are visited one by one; else from the cursor.
    const auto selected = std::find_if(shown.begin(), shown.end(), [&](const Annotation* a) {
        return a->id == controller_->selected() && a->begin == t;
    });
    const Annotation* to = nullptr;
    if (selected != shown.end()) {
        const auto i = selected - shown.begin();
        const auto j = forward ? i + 1 : i - 1;
        if (j >= 0 && j < static_cast<std::ptrdiff_t>(shown.size())) {
            to = shown[static_cast<std::size_t>(j)];
        }
    } else if (forward) {
        const auto it = std::find_if(shown.begin(), shown.end(),
                                     [&](const Annotation* a) { return a->begin > t; });
        to = it != shown.end() ? *it : nullptr;
    } else {
        const auto it = std::find_if(shown.rbegin(), shown.rend(),
                                     [&](const Annotation* a) { return a->begin < t; });
        to = it != shown.rend() ? *it : nullptr;
    }
    if (to == nullptr) {
        window_->statusBar()->showMessage(forward ? tr("No annotation after the cursor")
                                                  : tr("No annotation before the cursor"),
                                          4000);
        return;
    }
    controller_->select(to->id);
    timeline_->setCursor(to->begin);
}

ClipExportDialog* AnnotationWorkspace::exportClip()
{
    if (!document_) {
        window_->statusBar()->showMessage(tr("Open a session to export clips of it."), 4000);
        return nullptr;
    }
    controller_->saveNow(); // the tool reads the annotations from the session
    ClipExportDialog::Setup setup;
    setup.sessionFolder = QString::fromStdString(document_->session.folder().string());
    setup.annotations = &controller_->set();
    setup.selected = controller_->selected();
    setup.range = bar_->view();
    setup.recording = timeline_->range();
    for (const ManifestVideo& v : document_->session.manifest().videos) {
        setup.views << QString::fromStdString(v.view);
    }
    setup.shownSettings = shownSettings_;
    setup.beforeStart = [this](QString& why) {
        if (controller_->saveNow()) {
            return true;
        }
        why = tr("The annotations could not be saved, so the clip would show old ones; see the "
                 "Annotations panel.");
        return false;
    };
    delete clipDialog_; // one at a time, for the session open now
    clipDialog_ = new ClipExportDialog(setup, window_);
    clipDialog_->setAttribute(Qt::WA_DeleteOnClose);
    clipDialog_->show();
    return clipDialog_;
}

void AnnotationWorkspace::findNearFalls()
{
    runProposals(true);
}

void AnnotationWorkspace::proposeRepetitions()
{
    runProposals(false);
}

void AnnotationWorkspace::runProposals(bool nearFalls)
{
    if (!document_ || !document_->synced || watcher_.isRunning()) {
        const QString why = !document_ ? tr("Open a session first.")
                            : watcher_.isRunning()
                                ? tr("Proposals are being made already.")
                                : tr("Proposals need the session synchronized: %1")
                                      .arg(QString::fromStdString(document_->syncError));
        (nearFalls ? review_->status() : panel_->status())->setText(why);
        emit proposalsSettled();
        return;
    }
    proposingNearFalls_ = nearFalls;
    (nearFalls ? review_->status() : panel_->status())
        ->setText(nearFalls ? tr("Looking for near-fall candidates...")
                            : tr("Looking for the ADL repetitions..."));
    review_->findButton()->setEnabled(false);
    const std::shared_ptr<const SessionDocument> doc = document_;
    proposalFor_ = doc;
    watcher_.setFuture(QtConcurrent::run([doc, nearFalls]() {
        Proposed out;
        try {
            out.annotations = nearFalls
                                  ? AnnotationProposals::nearFalls(
                                        SessionNearFalls::find(doc->session, *doc->synced))
                                  : AnnotationProposals::repetitions(doc->session, *doc->synced);
        } catch (const Error& e) {
            out.error = QString::fromStdString(e.what());
        }
        return out;
    }));
}

void AnnotationWorkspace::onProposals()
{
    Proposed result = watcher_.result();
    const bool current = proposalFor_ == document_ && document_ != nullptr;
    proposalFor_.reset();
    refresh();
    if (!current) {
        return; // made for a session no longer open
    }
    QLabel* status = proposingNearFalls_ ? review_->status() : panel_->status();
    if (!result.error.isEmpty()) {
        status->setText(tr("No proposals: %1").arg(result.error));
    } else if (controller_->isOpen()) {
        const std::string tier = proposingNearFalls_ ? AnnotationProposals::kNearFallTier
                                                     : AnnotationProposals::kRepetitionTier;
        std::size_t kept = 0;
        if (proposingNearFalls_) {
            // A candidate already accepted is not proposed again.
            std::erase_if(result.annotations, [this](const Annotation& p) {
                for (const Annotation& a : controller_->set().annotations()) {
                    if (a.tier == AnnotationController::kReviewTier && a.begin < p.end &&
                        p.begin < a.end) {
                        return true;
                    }
                }
                return false;
            });
        }
        kept = result.annotations.size();
        if (controller_->replaceTier(tier, std::move(result.annotations),
                                     proposingNearFalls_ ? tr("Find near-fall candidates")
                                                         : tr("Propose repetitions"))) {
            status->setText(proposingNearFalls_
                                ? tr("%1 near-fall candidates to review (tier \"%2\").")
                                      .arg(kept)
                                      .arg(QString::fromStdString(tier))
                                : tr("%1 repetitions proposed in the tier \"%2\".")
                                      .arg(kept)
                                      .arg(QString::fromStdString(tier)));
        }
    }
    emit proposalsSettled();
}

} // namespace inertialab
