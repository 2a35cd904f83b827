#pragma once

#include "app/SessionDocument.h"
#include "core/body/SessionPose.h"

#include <QMainWindow>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QToolBar;
class QUndoStack;

namespace inertialab {

class AnnotationWorkspace;
class ComparisonJob;
class MountingPanel;
class PoseJob;
class SessionLoader;
class SyncReportDialog;
class SignalPlotWidget;
class TimelineBar;
class TimelineController;
class VideoPanel;
class VtkSceneWidget;

/// The workbench frame: the 3D view with the timeline under it, docks for signals, nodes, video
/// and annotations, the menus and the status bar.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Starts loading a session (its folder or its session.json) in the background;
    /// sessionLoaded() or sessionFailed() follow.
    void openSession(const QString& path);
    /// What reads sessions for openSession() (its disk-cache choice, for --bench-open).
    SessionLoader* sessionLoader() const { return loader_; }
    const SessionDocument* document() const { return document_.get(); }
    /// The moving body of the open session with the chosen estimator; null until computed.
    const SessionPose* pose() const { return pose_.get(); }
    /// The estimator id the pose was computed with.
    QString poseEstimator() const { return poseEstimator_; }
    /// False while the orientation and body steps run.
    bool isPoseSettled() const { return poseSettled_; }
    /// Chooses the estimator (an EstimatorRegistry id, "single:Z-Y-X" for an order) and
    /// recomputes from the orientation step.
    void setEstimator(const QString& id);
    /// The pose frame shown at the cursor, or -1 without a pose.
    std::ptrdiff_t currentFrame() const;
    static QString aboutText();

    VtkSceneWidget* sceneView() const { return scene_; }
    /// The window as shown, the 3D view's native window included (QWidget::grab() leaves it
    /// out): for --screenshot and tests.
    QImage screenshot();
    SignalPlotWidget* signalPlot() const { return plot_; }
    QTableWidget* nodeTable() const { return nodeTable_; }
    TimelineController* timeline() const { return timeline_; }
    TimelineBar* timelineBar() const { return timelineBar_; }
    QComboBox* estimatorChoice() const { return estimatorChoice_; }
    MountingPanel* mountingPanel() const { return mounting_; }
    VideoPanel* videoPanel() const { return video_; }
    QComboBox* compareChoice() const { return compareChoice_; }
    /// The comparison body per frame (a second estimator or the truth); null without one.
    const std::vector<BodyPose>* comparison() const { return comparison_.get(); }
    /// What the plot shows, now and for the sessions opened next: "joints", "inclination",
    /// "difference"; anything else: the first node's signals.
    void setPlotChoice(const QString& what);
    /// Draws the comparison beside the avatar (1 m to its right) instead of over it.
    void setSideBySide(bool sideBySide);
    QUndoStack* undoStack() const { return undo_; }
    const std::map<int, MountingCorrection>& corrections() const { return corrections_; }
    /// Ctrl+S: the processing settings (mounting corrections, video offsets) into the session's
    /// processing folder, atomically. False (and a message) when it cannot be written.
    bool saveSettings();
    /// The window's size and dock layout as the user left them (kept when the window closes).
    void restoreLayout();
    QString lastError() const { return lastError_; }
    SyncReportDialog* syncReportDialog() const { return syncDialog_; }
    AnnotationWorkspace* annotations() const { return annotations_; }
    /// The mounting corrections or video offsets differ from those last saved or loaded
    /// (annotations save themselves and never count).
    bool hasUnsavedSettings() const;

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

signals:
    void sessionLoaded();
    void sessionFailed(const QString& message);
    /// A pose run ended (computed, failed or cancelled).
    void poseSettled();
    /// A comparison was computed or failed.
    void comparisonSettled();

private:
    void buildMenus();
    void buildPlaybackMenu();
    void buildToolBar();
    void buildDocks();
    void startPose();
    void onPoseFinished(const std::shared_ptr<const SessionPose>& pose,
                        const SessionPoseOptions& options);
    void onPoseEnded(const QString& message);
    void showFrame();
    void applyCorrections(const std::map<int, MountingCorrection>& corrections);
    void editCorrection(int nodeId, const MountingCorrection& c, bool final);
    void updateTitle();
    SessionPoseOptions poseOptions() const;
    /// export-clip's options for the avatar and the videos as the window shows them; the
    /// mounting corrections and video offsets are written as files into `folder`.
    QStringList shownSettingsIn(const QString& folder) const;
    void startComparison();
    void fillCompareChoice();
    void chooseSession();
    void showAbout();
    void showSyncReport();
    void onLoaded(const std::shared_ptr<const SessionDocument>& document, const QString& folder);
    void onFailed(const QString& message, const QString& folder);
    void showNode(int index);
    void fillNodeTable();
    void rememberRecent(const QString& folder);
    void rebuildRecentMenu();
    void showVideos();
    void rememberSavedSettings();

    std::shared_ptr<const SessionDocument> document_;
    TimelineController* timeline_;
    SessionLoader* loader_;
    VtkSceneWidget* scene_;
    TimelineBar* timelineBar_;
    SignalPlotWidget* plot_ = nullptr;
    QComboBox* nodeChoice_ = nullptr;
    QTableWidget* nodeTable_ = nullptr;
    VideoPanel* video_ = nullptr;
    AnnotationWorkspace* annotations_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* sessionLabel_ = nullptr;
    QString lastError_;
    SyncReportDialog* syncDialog_ = nullptr;
    PoseJob* poseJob_;
    std::shared_ptr<const SessionPose> pose_;
    QString poseEstimator_;
    /// What the avatar shown was computed with (clips are made with the same); none before.
    std::optional<SessionPoseOptions> shownPoseOptions_;
    bool poseSettled_ = true;
    QToolBar* toolBar_ = nullptr;
    QComboBox* estimatorChoice_ = nullptr;
    QComboBox* rootChoice_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    MountingPanel* mounting_ = nullptr;
    QUndoStack* undo_ = nullptr;
    std::map<int, MountingCorrection> corrections_;
    std::map<int, MountingCorrection> savedCorrections_;
    std::map<std::string, TimeNs> savedOffsets_;
    QString folder_;
    ComparisonJob* compareJob_;
    QComboBox* compareChoice_ = nullptr;
    std::shared_ptr<const std::vector<BodyPose>> comparison_;
    bool sideBySide_ = false;
    QString preferredPlot_;
};

} // namespace inertialab
