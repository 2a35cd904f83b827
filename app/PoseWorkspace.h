#pragma once

#include "app/SessionDocument.h"
#include "core/body/BodyPose.h"
#include "core/body/SessionPose.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

class QComboBox;
class QMainWindow;
class QToolBar;
class QWidget;

namespace inertialab {

class ComparisonJob;
class MountingPanel;
class PoseJob;
class SignalPlotWidget;
class TimelineController;
class VtkSceneWidget;
class WorkbenchDocument;

/// Everything of the moving body in the workbench, observing the document: the Processing
/// toolbar (estimator, hip motion, camera, comparison), the pose computed off the GUI thread
/// and drawn in the 3D view at the timeline's cursor, the comparison's ghost, the Mounting
/// panel, and the Signals dock (a node's signals, or the body's angles).
class PoseWorkspace : public QObject {
    Q_OBJECT
public:
    PoseWorkspace(QMainWindow* window, WorkbenchDocument* document, TimelineController* timeline,
                  VtkSceneWidget* scene);
    ~PoseWorkspace() override;

    /// The body with the chosen estimator; null until computed.
    const SessionPose* pose() const { return pose_.get(); }
    /// The estimator id the pose was computed with.
    QString poseEstimator() const { return poseEstimator_; }
    /// False while the orientation and body steps run.
    bool isPoseSettled() const { return poseSettled_; }
    /// Chooses the estimator (an EstimatorRegistry id) and recomputes from the orientation step.
    void setEstimator(const QString& id);
    /// The pose frame shown at the cursor, or -1 without a pose.
    std::ptrdiff_t currentFrame() const;
    /// What the avatar shown was computed with (while a new pose is computed, the one still on
    /// screen; before any, what the next will be): clips are made with the same.
    SessionPoseOptions shownOptions() const;
    /// The comparison body per frame (a second estimator or the truth); null without one.
    const std::vector<BodyPose>* comparison() const { return comparison_.get(); }
    /// What the plot shows, now and for the sessions opened next: "joints", "inclination",
    /// "difference"; anything else: the first node's signals.
    void setPlotChoice(const QString& what);
    /// The Signals dock on a node's own signals (its index in the session).
    void showNodeSignals(int node);
    /// Draws the comparison beside the avatar (1 m to its right) instead of over it.
    void setSideBySide(bool sideBySide);
    /// Stops the pose being computed (the avatar keeps what it shows).
    void cancel();

    QToolBar* toolBar() const { return toolBar_; }
    QWidget* signalsPanel() const { return signalsPanel_; }
    SignalPlotWidget* signalPlot() const { return plot_; }
    MountingPanel* mountingPanel() const { return mounting_; }
    QComboBox* estimatorChoice() const { return estimatorChoice_; }
    QComboBox* compareChoice() const { return compareChoice_; }

signals:
    /// Work started or went on: `total` 0 while its extent is unknown.
    void progress(int done, int total);
    /// A pose run ended (computed, failed or cancelled).
    void poseSettled();
    /// A comparison was computed or failed.
    void comparisonSettled();

private:
    void buildToolBar();
    void buildSignalsPanel();
    void onOpened();
    void startPose();
    void onPoseFinished(const std::shared_ptr<const SessionPose>& pose,
                        const SessionPoseOptions& options);
    void onPoseEnded(const QString& message);
    void onCorrectionsChanged();
    void showFrame();
    void showPlot(int index);
    void startComparison();
    void fillCompareChoice();
    SessionPoseOptions poseOptions() const;
    void showMessage(const QString& text);

    QMainWindow* window_;
    WorkbenchDocument* document_;
    TimelineController* timeline_;
    VtkSceneWidget* scene_;
    PoseJob* poseJob_;
    ComparisonJob* compareJob_;
    QToolBar* toolBar_ = nullptr;
    QComboBox* estimatorChoice_ = nullptr;
    QComboBox* rootChoice_ = nullptr;
    QComboBox* compareChoice_ = nullptr;
    QWidget* signalsPanel_ = nullptr;
    QComboBox* plotChoice_ = nullptr;
    SignalPlotWidget* plot_ = nullptr;
    MountingPanel* mounting_;
    /// The session the pose and the comparison are of (the document's, once it is drawn).
    std::shared_ptr<const SessionDocument> session_;
    std::shared_ptr<const SessionPose> pose_;
    QString poseEstimator_;
    std::optional<SessionPoseOptions> shownOptions_;
    bool poseSettled_ = true;
    std::shared_ptr<const std::vector<BodyPose>> comparison_;
    bool sideBySide_ = false;
    QString preferredPlot_;
};

} // namespace inertialab
