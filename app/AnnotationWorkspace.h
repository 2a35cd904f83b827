#pragma once

#include "app/SessionDocument.h"
#include "core/annotate/Annotation.h"

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>

#include <functional>
#include <memory>
#include <vector>

class QAction;
class QMainWindow;

namespace inertialab {

class AnnotationController;
class AnnotationEditDialog;
class ClipExportDialog;
class AnnotationPanel;
class AnnotationTrack;
class NearFallReviewPanel;
class TimelineBar;
class TimelineController;
class WorkbenchDocument;

/// Everything of annotating in the workbench, wired together: the controller (the set, undo,
/// autosave), the track under the timeline, the Annotations and Near-fall review panels, the
/// edit dialog, the keys (I, O, Alt+Left/Right, Del, F2, Esc) and the proposals, which run off
/// the GUI thread.
class AnnotationWorkspace : public QObject {
    Q_OBJECT
public:
    /// Follows the document's session (its annotations) and keeps its edits on the document's
    /// undo stack.
    AnnotationWorkspace(QMainWindow* window, WorkbenchDocument* document,
                        TimelineController* timeline, TimelineBar* bar);
    ~AnnotationWorkspace() override;

    /// The session's annotations (a new document), or none (null).
    void setDocument(std::shared_ptr<const SessionDocument> document);
    /// Saves what is pending (the window closes); false when it could not be.
    bool flush();
    /// Every annotation to an .eaf (the videos linked at the window's offsets), .csv or .json;
    /// false (and the sentence in the panel) when it cannot be written.
    bool exportTo(const QString& file);

    AnnotationController* controller() const { return controller_; }
    AnnotationTrack* track() const { return track_; }
    AnnotationPanel* panel() const { return panel_; }
    NearFallReviewPanel* review() const { return review_; }
    /// The Annotate menu's actions.
    const std::vector<QAction*>& actions() const { return actions_; }

    /// Opens the edit dialog (modal) for the annotation.
    void edit(const QString& id);
    void findNearFalls();
    void proposeRepetitions();
    /// Alt+Right, Alt+Left: the cursor to the next (previous) annotation shown, selected.
    void jump(bool forward);
    /// Ctrl+E: the clip export dialog (not modal) for the selection, a tier or the visible
    /// range; null without a session.
    ClipExportDialog* exportClip();
    /// What makes a clip's avatar and videos the window's (ClipExportDialog::Setup).
    void setShownSettings(std::function<QStringList(const QString& folder)> shownSettings)
    {
        shownSettings_ = std::move(shownSettings);
    }

signals:
    /// A proposal run ended (found, or failed with a message in the panels).
    void proposalsSettled();

private:
    struct Proposed {
        std::vector<Annotation> annotations;
        QString error;
    };
    void refresh();
    /// Accepts or rejects a near-fall candidate, then selects the next one to review.
    void decide(const QString& id, bool accept);
    void runProposals(bool nearFalls);
    void onProposals();
    void addAction(const QString& text, const char* name, const QKeySequence& key,
                   const std::function<void()>& slot);

    QMainWindow* window_;
    WorkbenchDocument* workbench_;
    TimelineController* timeline_;
    TimelineBar* bar_;
    std::function<QStringList(const QString& folder)> shownSettings_;
    QPointer<ClipExportDialog> clipDialog_;     ///< the open one (it deletes itself on close)
    QPointer<AnnotationEditDialog> editDialog_; ///< the open one (modal, on edit()'s stack)
    AnnotationController* controller_;
    AnnotationTrack* track_;
    AnnotationPanel* panel_;
    NearFallReviewPanel* review_;
    std::vector<QAction*> actions_;
    std::shared_ptr<const SessionDocument> document_;
    QFutureWatcher<Proposed> watcher_;
    bool proposingNearFalls_ = false;
    /// The session a running proposal is for: its result is dropped for any other.
    std::shared_ptr<const SessionDocument> proposalFor_;
};

} // namespace inertialab
