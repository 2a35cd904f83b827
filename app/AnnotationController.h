#pragma once

#include "core/Time.h"
#include "core/annotate/AnnotationSet.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

class QUndoStack;

namespace inertialab {

/// The open session's annotations as the workbench edits them: every edit is one step on the
/// window's undo stack, and edits are saved to processing/annotations.json (atomically) at
/// most a second after the first unsaved one, so nothing is lost however the window ends.
/// Also holds what the views share: the selected annotation, the tier and label new
/// annotations get, and the in point set with I.
class AnnotationController : public QObject {
    Q_OBJECT
public:
    /// Where accepted near-fall candidates go.
    static constexpr const char* kReviewTier = "near-fall review";
    static constexpr int kAutosaveMs = 1000;

    AnnotationController(QUndoStack* undo, QObject* parent = nullptr);
    ~AnnotationController() override;

    /// Saves what is pending, then reads the session's annotations; when it has none yet and
    /// its manifest names an annotations file (.json, .csv, .eaf), that is the starting point.
    /// Returns a sentence when something could not be read: the set then starts empty, and the
    /// unreadable file is kept aside (renamed, see message()) before the first save.
    QString open(const std::filesystem::path& sessionFolder,
                 const std::optional<std::filesystem::path>& manifestFile);
    /// Saves what is pending and forgets the session.
    void close();
    bool isOpen() const { return !file_.empty(); }
    const AnnotationSet& set() const { return set_; }
    const std::filesystem::path& file() const { return file_; }
    /// True while an edit waits for the autosave.
    bool hasPendingSave() const { return dirty_; }
    /// Saves now if an edit waits; false (and message()) when the file cannot be written
    /// (tried again every few seconds while edits wait).
    bool saveNow();
    /// Where the unsaved edits went when a save failed as the session closed (a copy in the
    /// temporary folder); empty otherwise.
    const std::filesystem::path& recoveryFile() const { return recovery_; }
    /// Why the last save failed ("...: Read-only file system."); empty after a save worked.
    const QString& lastSaveError() const { return lastSaveError_; }
    /// Writes the set as it is to a copy in the temporary folder, where a session that cannot
    /// be written to (read-only, a full disk) keeps the edits; the copy's path, or empty when
    /// that failed too (message() says why).
    std::filesystem::path keepRecoveryCopy();

    QString author() const { return author_; }
    void setAuthor(const QString& author);

    std::string currentTier() const { return currentTier_; }
    std::string currentLabel() const { return currentLabel_; }
    void setCurrentTier(const std::string& tier);
    void setCurrentLabel(const std::string& label);

    std::string selected() const { return selected_; }
    void select(const std::string& id);

    std::optional<TimeNs> markIn() const { return markIn_; }
    void setMarkIn(std::optional<TimeNs> t);
    /// O: an annotation from the in point to `t` (either order) in the current tier with the
    /// current label; without an in point, an instant at `t`. Returns its id.
    std::optional<std::string> markOut(TimeNs t);

    /// Each edit below is one undo step; a refused edit changes nothing and says why
    /// through message().
    std::optional<std::string> create(const std::string& tier, TimeRange range);
    bool setTimes(const std::string& id, TimeRange range);
    /// Replaces the annotation with the same id (the edit dialog's result).
    bool replace(Annotation annotation);
    bool remove(const std::string& id);
    bool addTier(const std::string& name);
    bool replaceTier(const std::string& tier, std::vector<Annotation> annotations,
                     const QString& what);
    /// Adds everything the file holds (AnnotationImport) as one step.
    bool import(const std::filesystem::path& file);
    /// Every annotation of `from` moves to the tier `to` (made when new) as one step, by the
    /// author; `from` goes. Accepting the proposed ADL repetitions.
    bool moveTier(const std::string& from, const std::string& to);
    /// A near-fall candidate becomes a near-fall annotation in kReviewTier, by the author.
    bool accept(const std::string& id);
    /// The candidate is deleted.
    bool reject(const std::string& id);

signals:
    /// The set changed (an edit, undo, redo, or another session).
    void changed();
    void selectionChanged(const QString& id);
    void markInChanged();
    void currentChanged();
    /// A refused edit or a failed save, in a sentence.
    void message(const QString& text);
    void saved(const QString& file);

private:
    /// Pushes one undo step from the current set to `after`.
    void commit(const QString& text, AnnotationSet after);
    void apply(const AnnotationSet& set);
    bool attempt(const QString& what, const std::function<void(AnnotationSet&)>& edit);
    /// The author and modified time of an edit; created too for a new annotation.
    void stamp(Annotation& a, bool isNew) const;

    QUndoStack* undo_;
    AnnotationSet set_;
    std::filesystem::path file_;
    bool dirty_ = false;
    bool unreadable_ = false; ///< the file on disk could not be read: keep it before saving
    std::filesystem::path recovery_;
    QString lastSaveError_;
    QTimer autosave_;
    QString author_;
    std::string currentTier_ = "ADL";
    std::string currentLabel_ = "ADL 1";
    std::string selected_;
    std::optional<TimeNs> markIn_;
};

} // namespace inertialab
