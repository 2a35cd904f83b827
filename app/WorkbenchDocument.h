#pragma once

#include "app/SessionDocument.h"
#include "core/body/MountingCorrection.h"
#include "core/pipeline/ProcessingSettings.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>
#include <string>

class QUndoStack;

namespace inertialab {

/// The workbench's state for the open session, which the workspaces (pose, video, annotations)
/// observe: the processed session, the processing settings the user chooses (mounting
/// corrections, video offsets, estimator, hip motion), the undo stack of their edits and
/// whether they differ from what the session's processing folder holds. No widgets.
class WorkbenchDocument : public QObject {
    Q_OBJECT
public:
    explicit WorkbenchDocument(QObject* parent = nullptr);
    ~WorkbenchDocument() override;

    /// The session as processed; null before one is open.
    const std::shared_ptr<const SessionDocument>& processed() const { return processed_; }
    /// The folder as the user gave it (the window's title).
    const QString& folder() const { return folder_; }
    const ProcessingSettings& settings() const { return settings_; }
    QUndoStack* undoStack() const { return undo_; }

    /// Makes `processed` the open session: its saved mounting corrections and video offsets
    /// are read (the estimator and hip choices carry over), the undo stack is cleared, and
    /// opened() follows. Returns a sentence per settings file that could not be read (the
    /// session opens without what it holds).
    QStringList open(std::shared_ptr<const SessionDocument> processed, const QString& folder);

    /// The estimator (an EstimatorRegistry id) and the hip's motion for the next pose.
    void setPoseChoice(const std::string& estimator, RootMotion root);
    /// An edit of a node's correction, undoable; the edits of one slider drag (`final` false
    /// until its last) make one step.
    void editCorrection(int nodeId, const MountingCorrection& correction, bool final);
    /// Every correction back to none, as one undoable step.
    void resetCorrections();
    /// Applies corrections as they are (what the undo stack's commands call).
    void setCorrections(const std::map<int, MountingCorrection>& corrections);
    /// A camera's offset (by its file in session.json), as its undo command applies it.
    void setVideoOffset(const std::string& file, TimeNs offset);

    /// The corrections or the video offsets differ from those last saved or read
    /// (annotations save themselves and never count).
    bool isModified() const;
    /// The corrections (and, with videos, the offsets) into the processing folder, atomically.
    /// Throws Error naming the file that could not be written.
    void save();

signals:
    /// A session was opened (settings read, undo stack empty).
    void opened();
    void correctionsChanged();
    void videoOffsetsChanged();
    /// isModified() may have changed.
    void modifiedChanged();

private:
    std::shared_ptr<const SessionDocument> processed_;
    QString folder_;
    ProcessingSettings settings_;
    ProcessingSettings saved_;
    QUndoStack* undo_;
};

} // namespace inertialab
