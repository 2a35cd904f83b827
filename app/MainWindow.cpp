#include "app/MainWindow.h"

#include "app/AnnotationController.h"
#include "app/AnnotationWorkspace.h"
#include "app/ComparisonJob.h"
#include "app/MountingEditCommand.h"
#include "app/PoseJob.h"
#include "app/SessionLoader.h"
#include "app/SyncReportDialog.h"
#include "app/VideoOffsetCommand.h"
#include "app/VideoPanel.h"
#include "core/Error.h"
#include "core/analysis/RestPhases.h"
#include "core/body/MountingSettings.h"
#include "core/body/NodePlacement.h"
#include "core/body/SegmentAngles.h"
#include "core/simulate/GroundTruth.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/pipeline/ProcessingSettings.h"
#include "core/video/VideoSyncSettings.h"
#include "widgets/AnnotationPanel.h"
#include "widgets/MountingPanel.h"
#include "widgets/NearFallReviewPanel.h"
#include "widgets/NodePalette.h"
#include "widgets/SignalPlotWidget.h"
#include "widgets/TimelineBar.h"
#include "widgets/TimelineController.h"
#include "widgets/VtkSceneWidget.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>
#include <QtGlobal>
#include <vtkVersion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <tuple>

extern "C" {
#include <libavutil/avutil.h>
}

namespace inertialab {
namespace {

constexpr int kMaxRecent = 8;
constexpr const char* kRecentKey = "session/recent";

/// The estimators offered, with the id EstimatorRegistry knows them by.
std::vector<std::pair<QString, QString>> estimatorChoices()
{
    std::vector<std::pair<QString, QString>> choices;
    for (const EstimatorRegistry::Choice& c : EstimatorRegistry::choices()) {
        choices.emplace_back(QString::fromStdString(c.id), QString::fromStdString(c.label));
    }
    return choices;
}

} // namespace

QImage MainWindow::screenshot()
{
    QImage image = grab().toImage();
    const QImage scene = scene_->grabFramebuffer();
    if (!scene.isNull() && scene_->isVisible()) {
        QPainter painter(&image);
        const QPoint at = scene_->mapTo(this, QPoint(0, 0));
        painter.drawImage(QRect(at, scene_->size()), scene);
    }
    return image;
}

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent)
    , timeline_(new TimelineController(this))
    , loader_(new SessionLoader(this))
    , scene_(new VtkSceneWidget(this))
    , timelineBar_(new TimelineBar(timeline_, this))
    , poseJob_(new PoseJob(this))
    , undo_(new QUndoStack(this))
    , compareJob_(new ComparisonJob(this))
{
    setWindowTitle(tr("InertiaLab"));
    setObjectName("mainWindow");
    setAcceptDrops(true); // drop a session folder or its session.json
    resize(1600, 1000);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);

    auto* centre = new QWidget(this);
    auto* layout = new QVBoxLayout(centre);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    scene_->setObjectName("sceneView");
    layout->addWidget(scene_, 1);
    layout->addWidget(timelineBar_);
    setCentralWidget(centre);

    buildDocks();
    buildToolBar();
    buildMenus();

    progress_ = new QProgressBar(this);
    progress_->setMaximumWidth(220);
    progress_->setVisible(false);
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->setObjectName("cancelButton");
    cancelButton_->setVisible(false);
    connect(cancelButton_, &QPushButton::clicked, this, [this] {
        // Whichever step runs: reading the session, or its body.
        if (loader_->isRunning()) {
            loader_->cancel();
        } else {
            poseJob_->cancel();
        }
    });
    sessionLabel_ = new QLabel(tr("No session open"), this);
    statusBar()->addPermanentWidget(sessionLabel_);
    statusBar()->addPermanentWidget(progress_);
    statusBar()->addPermanentWidget(cancelButton_);
    statusBar()->showMessage(tr("Open a session with File > Open session... (Ctrl+O)"));

    connect(loader_, &SessionLoader::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
        statusBar()->showMessage(
            tr("Reading node %1 of %2...").arg(done + 1 > total ? total : done + 1).arg(total));
    });
    connect(loader_, &SessionLoader::loaded, this, &MainWindow::onLoaded);
    connect(loader_, &SessionLoader::cancelled, this, [this](const QString& folder) {
        progress_->setVisible(false);
        cancelButton_->setVisible(false);
        statusBar()->showMessage(tr("Opening %1 was cancelled").arg(folder));
        emit sessionFailed(tr("cancelled"));
    });
    connect(loader_, &SessionLoader::failed, this, &MainWindow::onFailed);
    connect(timeline_, &TimelineController::cursorChanged, plot_, &SignalPlotWidget::setCursor);
    connect(plot_, &TimeSeriesPlot::seekRequested, timeline_, &TimelineController::setCursor);
    connect(timeline_, &TimelineController::cursorChanged, this, &MainWindow::showFrame);
    connect(timeline_, &TimelineController::cursorChanged, video_, &VideoPanel::showTime);
    connect(timeline_, &TimelineController::playingChanged, video_, &VideoPanel::setPlaying);
    connect(poseJob_, &PoseJob::progress, this, [this](int done, int total) {
        progress_->setRange(0, total);
        progress_->setValue(done);
        statusBar()->showMessage(tr("Estimating orientations: node %1 of %2...")
                                     .arg(std::min(done + 1, total))
                                     .arg(total));
    });
    connect(poseJob_, &PoseJob::finished, this, &MainWindow::onPoseFinished);
    connect(poseJob_, &PoseJob::failed, this, &MainWindow::onPoseEnded);
    connect(poseJob_, &PoseJob::cancelled, this,
            [this] { onPoseEnded(tr("Cancelled: the avatar shows no pose.")); });
    connect(compareJob_, &ComparisonJob::finished, this,
            [this](const std::shared_ptr<const ComparisonJob::Track>& track, const QString&) {
                comparison_ = track;
                statusBar()->showMessage(
                    tr("Comparing with %1 (the ghost)").arg(compareChoice_->currentText()));
                showFrame();
                if (nodeChoice_->currentData().toString() == "difference") {
                    showNode(nodeChoice_->currentIndex());
                }
                emit comparisonSettled();
            });
    connect(compareJob_, &ComparisonJob::failed, this, [this](const QString& message) {
        comparison_.reset();
        showFrame();
        auto* box = new QMessageBox(QMessageBox::Warning, tr("No comparison"), message,
                                    QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
        emit comparisonSettled();
    });
}

void MainWindow::restoreLayout()
{
    const QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow()
{
    // The undo stack says "clean changed" as it is destroyed with unsaved edits, which would
    // reach updateTitle() after this window's part of the object is gone.
    undo_->disconnect(this);
}

void MainWindow::buildDocks()
{
    auto* signalsPanel = new QWidget(this);
    auto* signalsLayout = new QVBoxLayout(signalsPanel);
    signalsLayout->setContentsMargins(4, 4, 4, 4);
    nodeChoice_ = new QComboBox(signalsPanel);
    nodeChoice_->setObjectName("nodeChoice");
    nodeChoice_->setEnabled(false);
    nodeChoice_->addItem(tr("no session open"));
    plot_ = new SignalPlotWidget(signalsPanel);
    signalsLayout->addWidget(nodeChoice_);
    signalsLayout->addWidget(plot_, 1);
    connect(nodeChoice_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &MainWindow::showNode);

    nodeTable_ = new QTableWidget(0, 8, this);
    nodeTable_->setObjectName("nodeTable");
    nodeTable_->setHorizontalHeaderLabels({tr("Node"), tr("Location"), tr("Samples"),
                                           tr("Duration"), tr("Rate (Hz)"), tr("Missing"),
                                           tr("Clipped"), tr("Calibration")});
    nodeTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    nodeTable_->horizontalHeader()->setStretchLastSection(true);
    nodeTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    nodeTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    nodeTable_->verticalHeader()->hide();
    connect(nodeTable_, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0) {
            nodeChoice_->setCurrentIndex(row);
        }
    });

    video_ = new VideoPanel(this);
    video_->setObjectName("videoPanel");
    connect(
        video_, &VideoPanel::offsetEdited, this, [this](int camera, qint64 before, qint64 after) {
            undo_->push(new VideoOffsetCommand(camera, before, after, [this](int c, TimeNs offset) {
                video_->setOffset(c, offset);
            }));
        });
    annotations_ = new AnnotationWorkspace(this, timeline_, timelineBar_, undo_);
    annotations_->setShownSettings(
        [this](const QString& folder) { return shownSettingsIn(folder); });

    auto addDock = [this](const QString& title, const QString& name, QWidget* content,
                          Qt::DockWidgetArea area) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(content);
        addDockWidget(area, dock);
        return dock;
    };
    QDockWidget* signalsDock =
        addDock(tr("Signals"), "signalsDock", signalsPanel, Qt::RightDockWidgetArea);
    QDockWidget* nodesDock =
        addDock(tr("Nodes"), "nodesDock", nodeTable_, Qt::BottomDockWidgetArea);
    QDockWidget* videoDock = addDock(tr("Video"), "videoDock", video_, Qt::RightDockWidgetArea);
    QDockWidget* annotationsDock = addDock(tr("Annotations"), "annotationsDock",
                                           annotations_->panel(), Qt::BottomDockWidgetArea);
    QDockWidget* reviewDock = addDock(tr("Near-fall review"), "nearFallReviewDock",
                                      annotations_->review(), Qt::BottomDockWidgetArea);
    mounting_ = new MountingPanel(this);
    mounting_->setObjectName("mountingPanel");
    QDockWidget* mountingDock =
        addDock(tr("Mounting"), "mountingDock", mounting_, Qt::RightDockWidgetArea);
    connect(mounting_, &MountingPanel::correctionEdited, this, &MainWindow::editCorrection);
    connect(mounting_, &MountingPanel::resetRequested, this, [this] {
        if (corrections_.empty()) {
            return;
        }
        undo_->push(new MountingEditCommand(
            corrections_, {}, [this](const auto& c) { applyCorrections(c); }, -1, false));
    });
    splitDockWidget(signalsDock, videoDock, Qt::Vertical);
    tabifyDockWidget(videoDock, mountingDock);
    videoDock->raise();
    tabifyDockWidget(nodesDock, annotationsDock);
    tabifyDockWidget(annotationsDock, reviewDock);
    nodesDock->raise();
    resizeDocks({signalsDock}, {620}, Qt::Horizontal);
    resizeDocks({signalsDock, videoDock}, {520, 340}, Qt::Vertical);
    resizeDocks({nodesDock}, {230}, Qt::Vertical);
}

void MainWindow::buildToolBar()
{
    toolBar_ = addToolBar(tr("Processing"));
    toolBar_->setObjectName("processingToolBar");
    toolBar_->addWidget(new QLabel(tr(" Orientation: "), toolBar_));
    estimatorChoice_ = new QComboBox(toolBar_);
    estimatorChoice_->setObjectName("estimatorChoice");
    estimatorChoice_->setToolTip(tr("Orientation estimator; switching recomputes the body"));
    for (const auto& [id, label] : estimatorChoices()) {
        estimatorChoice_->addItem(label, id);
    }
    toolBar_->addWidget(estimatorChoice_);
    connect(estimatorChoice_, qOverload<int>(&QComboBox::activated), this,
            [this](int) { startPose(); });
    toolBar_->addWidget(new QLabel(tr("  Hip: "), toolBar_));
    rootChoice_ = new QComboBox(toolBar_);
    rootChoice_->setObjectName("rootChoice");
    rootChoice_->addItem(tr("fixed (thesis)"), "fixed");
    rootChoice_->addItem(tr("foot contact"), "feet");
    rootChoice_->setCurrentIndex(1); // sitting down then sits on the chair, not in the air
    rootChoice_->setToolTip(tr("Root motion: the hip stays where it stood, or the stance foot "
                               "stays planted so walking moves and stairs climb"));
    toolBar_->addWidget(rootChoice_);
    connect(rootChoice_, qOverload<int>(&QComboBox::activated), this, [this](int) { startPose(); });
    toolBar_->addSeparator();
    using Preset = VtkSceneWidget::CameraPreset;
    const std::array<std::tuple<QString, QString, Preset, QKeySequence>, 4> presets = {
        {{tr("Front"), "cameraFront", Preset::Front, QKeySequence(Qt::CTRL | Qt::Key_1)},
         {tr("Side"), "cameraSide", Preset::Side, QKeySequence(Qt::CTRL | Qt::Key_2)},
         {tr("Top"), "cameraTop", Preset::Top, QKeySequence(Qt::CTRL | Qt::Key_3)},
         {tr("3/4"), "cameraPerspective", Preset::Perspective,
          QKeySequence(Qt::CTRL | Qt::Key_4)}}};
    for (const auto& [label, name, preset, key] : presets) {
        QAction* a =
            toolBar_->addAction(label, this, [this, p = preset] { scene_->setCameraPreset(p); });
        a->setObjectName(name);
        a->setShortcut(key);
        a->setToolTip(tr("%1 view (%2)").arg(label, key.toString(QKeySequence::NativeText)));
    }
    QAction* follow = toolBar_->addAction(tr("Follow"));
    follow->setObjectName("cameraFollow");
    follow->setCheckable(true);
    follow->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_5));
    follow->setToolTip(tr("Move the camera with the hip (Ctrl+5)"));
    connect(follow, &QAction::toggled, scene_, &VtkSceneWidget::setFollow);
    toolBar_->addSeparator();
    toolBar_->addWidget(new QLabel(tr(" Compare: "), toolBar_));
    compareChoice_ = new QComboBox(toolBar_);
    compareChoice_->setObjectName("compareChoice");
    compareChoice_->setToolTip(tr("A ghost avatar: the ground truth (simulated sessions) or a "
                                  "second estimator; the plots can show the angle between the "
                                  "two per segment"));
    fillCompareChoice();
    toolBar_->addWidget(compareChoice_);
    connect(compareChoice_, qOverload<int>(&QComboBox::activated), this,
            [this](int) { startComparison(); });
    QAction* beside = toolBar_->addAction(tr("Side by side"));
    beside->setObjectName("compareSideBySide");
    beside->setCheckable(true);
    beside->setToolTip(tr("The ghost 1 m to the avatar's right instead of over it"));
    connect(beside, &QAction::toggled, this, &MainWindow::setSideBySide);
}

void MainWindow::fillCompareChoice()
{
    const QSignalBlocker block(compareChoice_);
    compareChoice_->clear();
    compareChoice_->addItem(tr("nothing"), QString());
    if (document_ && GroundTruth::existsIn(document_->session.folder())) {
        compareChoice_->addItem(tr("ground truth"), "truth");
    }
    for (const auto& [id, label] : estimatorChoices()) {
        compareChoice_->addItem(label, id);
    }
}

void MainWindow::setPlotChoice(const QString& what)
{
    preferredPlot_ = what;
    const int i = nodeChoice_->findData(what);
    if (i >= 0) {
        nodeChoice_->setCurrentIndex(i);
    }
}

void MainWindow::setSideBySide(bool sideBySide)
{
    sideBySide_ = sideBySide;
    showFrame();
}

void MainWindow::startComparison()
{
    comparison_.reset();
    const QString what = compareChoice_->currentData().toString();
    if (!document_ || what.isEmpty()) {
        compareJob_->stop();
        showFrame();
        emit comparisonSettled();
        return;
    }
    statusBar()->showMessage(
        tr("Computing the comparison (%1)...").arg(compareChoice_->currentText()));
    compareJob_->start(document_, what, poseOptions());
}

void MainWindow::buildPlaybackMenu()
{
    QMenu* playback = menuBar()->addMenu(tr("&Playback"));
    auto add = [this, playback](const QString& text, const QString& name,
                                const QList<QKeySequence>& keys, auto slot) {
        QAction* a = playback->addAction(text, this, slot);
        a->setObjectName(name);
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WindowShortcut);
        return a;
    };
    TimelineController* t = timeline_;
    add(tr("Play / pause"), "actionPlay", {QKeySequence(Qt::Key_Space)}, [t] { t->togglePlay(); });
    playback->addSeparator();
    add(tr("Next frame"), "actionNextFrame", {QKeySequence(Qt::Key_Right)},
        [t] { t->stepFrames(1); });
    add(tr("Previous frame"), "actionPreviousFrame", {QKeySequence(Qt::Key_Left)},
        [t] { t->stepFrames(-1); });
    add(tr("Forward one second"), "actionNextSecond", {QKeySequence(Qt::SHIFT | Qt::Key_Right)},
        [t] { t->stepSeconds(1.0); });
    add(tr("Back one second"), "actionPreviousSecond", {QKeySequence(Qt::SHIFT | Qt::Key_Left)},
        [t] { t->stepSeconds(-1.0); });
    add(tr("To the start"), "actionStart", {QKeySequence(Qt::Key_Home)}, [t] { t->toStart(); });
    add(tr("To the end"), "actionEnd", {QKeySequence(Qt::Key_End)}, [t] { t->toEnd(); });
    playback->addSeparator();
    add(tr("Shuttle backwards"), "actionShuttleBack", {QKeySequence(Qt::Key_J)},
        [t] { t->shuttleBackward(); });
    add(tr("Shuttle stop"), "actionShuttleStop", {QKeySequence(Qt::Key_K)},
        [t] { t->shuttleStop(); });
    add(tr("Shuttle forwards"), "actionShuttleForward", {QKeySequence(Qt::Key_L)},
        [t] { t->shuttleForward(); });
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open session..."), this, &MainWindow::chooseSession);
    open->setShortcut(QKeySequence::Open);
    open->setObjectName("actionOpenSession");
    recentMenu_ = file->addMenu(tr("Open &recent"));
    recentMenu_->setObjectName("recentMenu");
    rebuildRecentMenu();
    QAction* save =
        file->addAction(tr("&Save processing settings"), this, [this] { saveSettings(); });
    save->setShortcut(QKeySequence::Save);
    save->setObjectName("actionSave");
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::closeAllWindows);
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName("actionQuit");

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = undo_->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("actionUndo");
    QAction* redo = undo_->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redo->setObjectName("actionRedo");
    edit->addAction(undo);
    edit->addAction(redo);
    connect(undo_, &QUndoStack::indexChanged, this, &MainWindow::updateTitle);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : findChildren<QDockWidget*>()) {
        viewMenu_->addAction(dock->toggleViewAction());
    }
    viewMenu_->addSeparator();
    QAction* syncReport =
        viewMenu_->addAction(tr("&Synchronization report..."), this, &MainWindow::showSyncReport);
    syncReport->setObjectName("actionSyncReport");
    QAction* reset =
        viewMenu_->addAction(tr("&Reset 3D camera"), scene_, &VtkSceneWidget::resetCamera);
    reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    buildPlaybackMenu();
    QMenu* annotate = menuBar()->addMenu(tr("&Annotate"));
    annotate->setObjectName("annotateMenu");
    for (QAction* a : annotations_->actions()) {
        annotate->addAction(a);
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About InertiaLab"), this, &MainWindow::showAbout);
    about->setObjectName("actionAbout");
}

QString MainWindow::aboutText()
{
    return tr("<h3>InertiaLab %1</h3>"
              "<p>Full-body inertial motion capture analysis workbench.</p>"
              "<p>Qt %2<br>VTK %3<br>FFmpeg %4</p>"
              "<p>License: GPL-3.0-or-later.</p>")
        .arg(QStringLiteral(INERTIALAB_VERSION), QString::fromLatin1(qVersion()),
             QString::fromLatin1(vtkVersion::GetVTKVersion()),
             QString::fromLatin1(av_version_info()));
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About InertiaLab"), aboutText());
}

void MainWindow::showSyncReport()
{
    if (!syncDialog_) {
        syncDialog_ = new SyncReportDialog(this);
    }
    const SyncReport* report = document_ && document_->sync ? &*document_->sync : nullptr;
    syncDialog_->show(report, document_ ? QString::fromStdString(document_->syncError) : QString());
    syncDialog_->raise();
}

void MainWindow::chooseSession()
{
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Open session folder"), QSettings().value("session/lastFolder").toString());
    if (!folder.isEmpty()) {
        QSettings().setValue("session/lastFolder", folder);
        openSession(folder);
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile()) {
        event->acceptProposedAction();
        openSession(urls.front().toLocalFile());
    }
}

void MainWindow::openSession(const QString& path)
{
    // A session folder, or its session.json (dropped, or given on the command line).
    const QFileInfo info(path);
    const QString folder = info.isFile() ? info.absolutePath() : path;
    if (loader_->isRunning()) {
        statusBar()->showMessage(tr("A session is still loading; wait for it to finish."));
        return;
    }
    progress_->setRange(0, 0);
    progress_->setVisible(true);
    cancelButton_->setVisible(true);
    statusBar()->showMessage(tr("Opening %1...").arg(folder));
    loader_->load(folder);
}

void MainWindow::onLoaded(const std::shared_ptr<const SessionDocument>& document,
                          const QString& folder)
{
    progress_->setVisible(false);
    poseJob_->cancel(); // the previous session's body, if it is still being computed
    document_ = document;
    lastError_.clear();
    const SessionManifest& m = document_->session.manifest();
    folder_ = folder;
    undo_->clear();
    corrections_.clear();
    try {
        corrections_ = MountingSettings::load(MountingSettings::pathIn(document_->session.folder()))
                           .corrections;
    } catch (const Error& e) {
        // Keep working without them; the sentence names the file. Not modal: batch modes
        // (--screenshot, --bench-scrub) must not wait for a click.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("Mounting corrections not read"),
                                    QString::fromStdString(e.what()), QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    }
    {
        std::vector<MountingPanel::NodeRow> rows;
        const auto& nodes = document_->session.nodes();
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            rows.push_back(
                {nodes[i].entry.id, nodes[i].entry.location, nodeColor(static_cast<int>(i))});
        }
        mounting_->setNodes(rows);
        for (const auto& [id, c] : corrections_) {
            mounting_->setCorrection(id, c);
        }
    }
    updateTitle();
    QString label = tr("Subject %1, %2 nodes, %3")
                        .arg(QString::fromStdString(m.subjectId))
                        .arg(document_->session.nodes().size())
                        .arg(QString::fromStdString(formatTime(document_->range.duration())));
    if (m.protocol.adl) {
        label += tr(", ADL %1").arg(*m.protocol.adl);
    }
    sessionLabel_->setText(label);
    const auto& warnings = document_->warnings;
    if (warnings.empty()) {
        statusBar()->showMessage(tr("Opened %1").arg(folder));
        statusBar()->setToolTip({});
    } else {
        statusBar()->showMessage(tr("Opened %1 with %n warning(s); hover here to read them",
                                    nullptr, static_cast<int>(warnings.size()))
                                     .arg(folder));
        QStringList lines;
        for (const std::string& w : warnings) {
            lines << QString::fromStdString(w);
        }
        statusBar()->setToolTip(lines.join('\n'));
    }

    fillNodeTable();
    if (syncDialog_ && syncDialog_->isVisible()) {
        showSyncReport();
    }
    {
        const QSignalBlocker block(nodeChoice_);
        nodeChoice_->clear();
        for (const SessionNode& node : document_->session.nodes()) {
            nodeChoice_->addItem(tr("Node %1 - %2: acc and gyro")
                                     .arg(node.entry.id)
                                     .arg(QString::fromStdString(toLabel(node.entry.location))));
            QPixmap swatch(12, 12);
            swatch.fill(nodeColor(nodeChoice_->count() - 1));
            nodeChoice_->setItemIcon(nodeChoice_->count() - 1, QIcon(swatch));
        }
        nodeChoice_->insertSeparator(nodeChoice_->count());
        nodeChoice_->addItem(tr("Joint angles (clinical conventions)"), "joints");
        nodeChoice_->addItem(tr("Segment inclination (the estimator's)"), "inclination");
        nodeChoice_->addItem(tr("Angle to the comparison, per segment"), "difference");
        nodeChoice_->setEnabled(true);
    }
    const int preferred = nodeChoice_->findData(preferredPlot_);
    if (preferred >= 0) {
        nodeChoice_->setCurrentIndex(preferred); // shown once the body is there
    } else {
        showNode(0);
    }

    showVideos();
    rememberSavedSettings();
    annotations_->setDocument(document_);
    pose_.reset();
    shownPoseOptions_.reset();
    scene_->clearBody();
    compareJob_->stop();
    comparison_.reset();
    fillCompareChoice();
    timeline_->setFrame(static_cast<TimeNs>(
        std::llround(1e9 / std::max(1.0, document_->session.manifest().samplingRateHz))));
    timeline_->setRange(document_->range);
    timeline_->setCursor(document_->range.begin);
    if (document_->synced) {
        // Rest and movement of the whole body, on the timeline.
        std::vector<const std::vector<Eigen::Vector3d>*> gyr;
        for (const SynchronizedNode& n : document_->synced->nodes) {
            gyr.push_back(&n.stream.gyr);
        }
        std::vector<PhaseStrip::Phase> phases;
        const double rate = document_->synced->report.rateHz;
        for (const RestPhases::Phase& p : RestPhases::of(gyr, rate)) {
            auto at = [&](std::size_t i) {
                return document_->range.begin +
                       static_cast<TimeNs>(std::llround(static_cast<double>(i) * 1e9 / rate));
            };
            phases.push_back({{at(p.begin), at(p.end)}, p.rest});
        }
        timelineBar_->setPhases(std::move(phases));
    }
    rememberRecent(folder);
    startPose();
    emit sessionLoaded();
}

void MainWindow::showVideos()
{
    const SessionManifest& m = document_->session.manifest();
    std::map<std::string, TimeNs> saved;
    const auto file = VideoSyncSettings::pathIn(document_->session.folder());
    try {
        saved = VideoSyncSettings::load(file).offsets;
    } catch (const Error& e) {
        statusBar()->showMessage(tr("Video offsets not read: %1").arg(e.what()));
    }
    std::vector<VideoPanel::Source> sources;
    for (const ManifestVideo& v : m.videos) {
        VideoPanel::Source s;
        s.view = QString::fromStdString(v.view);
        s.file = v.file.generic_string();
        s.path = QString::fromStdString((document_->session.folder() / v.file).string());
        const auto it = saved.find(s.file);
        s.offset = it != saved.end() ? it->second : v.offset;
        sources.push_back(std::move(s));
    }
    // The data's events to align a video on: each node's first motion start (eq 6.1).
    std::vector<VideoPanel::Event> events;
    TimeNs origin = 0;
    if (document_->sync) {
        const SyncReport& r = *document_->sync;
        origin = r.commonBeginTime();
        for (const NodeSyncReport& n : r.nodes) {
            if (!n.moves) {
                continue; // quiet standing: nothing to align a video on
            }
            const TimeNs t = r.motionStartTime(n);
            events.push_back({tr("%1 (node %2) starts moving, %3")
                                  .arg(QString::fromStdString(toLabel(n.location)))
                                  .arg(n.id)
                                  .arg(QString::fromStdString(formatTime(t - origin))),
                              t});
        }
        std::sort(events.begin(), events.end(),
                  [](const auto& a, const auto& b) { return a.sessionTime < b.sessionTime; });
        if (!events.empty()) {
            events.front().label += tr(" (the first)");
        }
    }
    video_->setSession(sources, origin, std::move(events));
    video_->showTime(timeline_->cursor());
}

void MainWindow::setEstimator(const QString& id)
{
    const int i = estimatorChoice_->findData(id);
    if (i < 0) {
        statusBar()->showMessage(tr("Unknown estimator %1").arg(id));
        return;
    }
    estimatorChoice_->setCurrentIndex(i);
    startPose();
}

SessionPoseOptions MainWindow::poseOptions() const
{
    SessionPoseOptions options;
    options.estimator = estimatorChoice_->currentData().toString().toStdString();
    options.root = rootChoice_->currentData().toString() == "feet" ? RootMotion::FootContact
                                                                   : RootMotion::FixedHip;
    options.corrections = corrections_;
    return options;
}

QStringList MainWindow::shownSettingsIn(const QString& folder) const
{
    // The avatar as shown (while a new pose is computed, the one still on screen); the videos
    // at their offsets now. Written even when saved: the clip never depends on what is on disk.
    const SessionPoseOptions pose = shownPoseOptions_ ? *shownPoseOptions_ : poseOptions();
    ProcessingSettings settings;
    settings.estimator = pose.estimator;
    settings.root = pose.root;
    settings.estimateMounting = pose.estimateMounting;
    settings.hingeHeading = pose.hingeHeading;
    settings.corrections = pose.corrections;
    if (video_->cameraCount() > 0) {
        settings.videoOffsets = video_->offsets();
    }
    const QString file = QDir(folder).filePath("settings.json");
    settings.save(file.toStdString());
    return {"--settings", file};
}

void MainWindow::applyCorrections(const std::map<int, MountingCorrection>& corrections)
{
    corrections_ = corrections;
    if (document_) {
        for (const SessionNode& n : document_->session.nodes()) {
            const auto c = corrections_.find(n.entry.id);
            mounting_->setCorrection(n.entry.id,
                                     c != corrections_.end() ? c->second : MountingCorrection{});
        }
    }
    if (!document_) {
        return;
    }
    if (!pose_ || poseJob_->isRunning()) {
        startPose(); // the run in flight has the old corrections: queue one with these
        return;
    }
    // Only the body step again, on the orientations already estimated.
    poseSettled_ = false;
    poseJob_->start(document_, poseOptions());
}

void MainWindow::editCorrection(int nodeId, const MountingCorrection& c, bool final)
{
    auto after = corrections_;
    if (c.isZero()) {
        after.erase(nodeId);
    } else {
        after[nodeId] = c;
    }
    if (after == corrections_) {
        return; // a slider clicked without moving: nothing to undo
    }
    undo_->push(new MountingEditCommand(
        corrections_, after, [this](const auto& m) { applyCorrections(m); }, nodeId, !final));
}

bool MainWindow::saveSettings()
{
    if (!document_) {
        return false;
    }
    const auto file = MountingSettings::pathIn(document_->session.folder());
    try {
        MountingSettings{corrections_}.save(file);
        if (video_->cameraCount() > 0) {
            VideoSyncSettings{video_->offsets()}.save(
                VideoSyncSettings::pathIn(document_->session.folder()));
        }
    } catch (const Error& e) {
        QMessageBox::warning(this, tr("Settings not saved"), QString::fromStdString(e.what()));
        return false;
    }
    rememberSavedSettings();
    statusBar()->showMessage(tr("Saved %1").arg(QString::fromStdString(file.string())));
    return true;
}

void MainWindow::updateTitle()
{
    if (folder_.isEmpty()) {
        setWindowTitle(tr("InertiaLab"));
        return;
    }
    setWindowTitle(tr("InertiaLab - %1%2").arg(folder_, hasUnsavedSettings() ? " *" : ""));
}

bool MainWindow::hasUnsavedSettings() const
{
    return document_ && (corrections_ != savedCorrections_ || video_->offsets() != savedOffsets_);
}

void MainWindow::rememberSavedSettings()
{
    savedCorrections_ = corrections_;
    savedOffsets_ = video_->offsets();
    updateTitle();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    while (!annotations_->flush()) {
        const auto answer = QMessageBox::question(
            this, tr("Annotations not saved"),
            tr("The annotations could not be saved (%1). Try again, close without them, or "
               "keep the window open?")
                .arg(QString::fromStdString(annotations_->controller()->file().string())),
            QMessageBox::Retry | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Retry);
        if (answer == QMessageBox::Cancel) {
            event->ignore();
            return;
        }
        if (answer == QMessageBox::Discard) {
            break;
        }
    }
    if (hasUnsavedSettings()) {
        const auto answer = QMessageBox::question(
            this, tr("Unsaved processing settings"),
            tr("The mounting corrections or video offsets have changed. Save them with the "
               "session's processing settings?"),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !saveSettings())) {
            event->ignore();
            return;
        }
    }
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    event->accept();
}

void MainWindow::startPose()
{
    if (!document_) {
        return;
    }
    const SessionPoseOptions options = poseOptions();
    poseSettled_ = false;
    progress_->setRange(0, 0);
    progress_->setVisible(true);
    cancelButton_->setVisible(true);
    statusBar()->showMessage(
        tr("Estimating orientations (%1)...").arg(estimatorChoice_->currentText()));
    poseJob_->start(document_, options);
}

void MainWindow::onPoseFinished(const std::shared_ptr<const SessionPose>& pose,
                                const SessionPoseOptions& options)
{
    progress_->setVisible(false);
    cancelButton_->setVisible(false);
    const bool first = !pose_;
    pose_ = pose;
    poseEstimator_ = QString::fromStdString(options.estimator);
    shownPoseOptions_ = options;
    std::array<bool, kSegmentCount> tracked{};
    for (Segment s : kAllSegments) {
        tracked[index(s)] = pose_->pose.tracked(s);
    }
    const BodyModel model(document_->session.manifest().segmentLengths);
    std::vector<BodyLocation> locations;
    for (const SessionNode& node : document_->session.nodes()) {
        locations.push_back(node.entry.location);
    }
    const std::vector<BodyAvatar::NodeBox> boxes =
        BodyAvatar::boxesFor(locations, model, pose_->mounts);
    if (first || !scene_->avatar()) {
        scene_->showBody(model, tracked, boxes);
    } else {
        // A retrack or another estimator: the same subject, new mounts.
        scene_->avatar()->setTracked(tracked);
        scene_->avatar()->setNodes(boxes);
    }
    showFrame();
    if (first) {
        scene_->setCameraPreset(VtkSceneWidget::CameraPreset::Perspective);
    }
    if (!nodeChoice_->currentData().toString().isEmpty()) {
        showNode(nodeChoice_->currentIndex()); // the body's plots follow the new pose
    }
    QString message = tr("Body from %1").arg(estimatorChoice_->currentText());
    if (!pose_->warnings.empty()) {
        message += tr(" (%n warning(s); see the status tip)", nullptr,
                      static_cast<int>(pose_->warnings.size()));
        QStringList lines;
        for (const std::string& w : pose_->warnings) {
            lines << QString::fromStdString(w);
        }
        statusBar()->setToolTip(lines.join('\n'));
    }
    statusBar()->showMessage(message);
    poseSettled_ = true;
    emit poseSettled();
}

void MainWindow::onPoseEnded(const QString& message)
{
    progress_->setVisible(false);
    cancelButton_->setVisible(false);
    if (!pose_) {
        scene_->clearBody();
    }
    statusBar()->showMessage(message);
    poseSettled_ = true;
    emit poseSettled();
}

std::ptrdiff_t MainWindow::currentFrame() const
{
    if (!pose_ || pose_->pose.size() == 0) {
        return -1;
    }
    return std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(timeline_->frameIndex()), 0,
                                      static_cast<std::ptrdiff_t>(pose_->pose.size()) - 1);
}

void MainWindow::showFrame()
{
    const std::ptrdiff_t i = currentFrame();
    if (i < 0) {
        return;
    }
    const BodyPose& shown = pose_->pose.poses[static_cast<std::size_t>(i)];
    scene_->setPose(shown);
    if (comparison_ && static_cast<std::size_t>(i) < comparison_->size()) {
        // The ghost stands where the avatar stands (orientations are what is compared), or 1 m
        // to its right.
        BodyPose ghost = (*comparison_)[static_cast<std::size_t>(i)];
        ghost.root =
            shown.root + (sideBySide_ ? Eigen::Vector3d(0, -1.0, 0) : Eigen::Vector3d::Zero());
        scene_->setGhostPose(&ghost);
    } else {
        scene_->setGhostPose(nullptr);
    }
}

void MainWindow::onFailed(const QString& message, const QString& folder)
{
    progress_->setVisible(false);
    cancelButton_->setVisible(false);
    lastError_ = message;
    statusBar()->showMessage(tr("Could not open %1").arg(folder));
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Could not open session"),
                                tr("The session could not be opened."), QMessageBox::Ok, this);
    box->setObjectName("sessionErrorBox");
    box->setInformativeText(message);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    emit sessionFailed(message);
}

void MainWindow::fillNodeTable()
{
    const auto& nodes = document_->session.nodes();
    nodeTable_->setRowCount(static_cast<int>(nodes.size()));
    for (int row = 0; row < static_cast<int>(nodes.size()); ++row) {
        const SessionNode& node = nodes[static_cast<std::size_t>(row)];
        const RecordingInspection& r = document_->inspections[static_cast<std::size_t>(row)];
        const QStringList cells = {
            QString::number(node.entry.id),
            QString::fromStdString(toLabel(node.entry.location)),
            QString::number(r.samples),
            QString::fromStdString(formatTime(r.duration)),
            QString::number(r.measuredRateHz, 'f', 2),
            QString::number(r.missingSamples),
            QString::number(r.clippedSamples),
            !node.recording.raw
                ? tr("in physical units (%1)").arg(QString::fromStdString(node.recording.format))
            : node.calibration.factoryDefaults ? tr("factory defaults (not calibrated)")
                                               : QString::fromStdString(node.calibration.source)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            if (col == 7 && node.calibration.factoryDefaults && node.recording.raw) {
                item->setForeground(QColor(200, 120, 0));
                item->setToolTip(tr("No calibration file: values use the factory zero levels and "
                                    "sensitivities and may be off by several percent."));
            }
            nodeTable_->setItem(row, col, item);
        }
    }
}

void MainWindow::showNode(int index)
{
    if (!document_ || index < 0) {
        plot_->clear();
        return;
    }
    const QString what = nodeChoice_->itemData(index).toString();
    if (what.isEmpty()) {
        if (index < static_cast<int>(document_->nodeCount())) {
            plot_->setStream(document_->stream(static_cast<std::size_t>(index)));
            plot_->setCursor(timeline_->cursor());
        }
        return; // (the separator)
    }
    if (!pose_) {
        plot_->clear();
        statusBar()->showMessage(tr("The body is not computed yet; its plots follow when it is."));
        return;
    }
    const PoseTrack& track = pose_->pose;
    const auto n = static_cast<qsizetype>(track.size());
    QVector<double> t(n);
    for (qsizetype i = 0; i < n; ++i) {
        t[i] = toSeconds(document_->range.begin) + static_cast<double>(i) / track.rateHz;
    }
    std::vector<TimeSeriesPlot::Row> rows;
    if (what == "joints") {
        // The same four hues in every row, named in each row's legend.
        const QColor right(38, 110, 210);
        const QColor left(220, 110, 30);
        const QColor third(40, 160, 60);
        const QColor fourth(150, 60, 170);
        auto series = [&](JointAngle a, const QColor& c) {
            QVector<double> y(n);
            for (qsizetype i = 0; i < n; ++i) {
                y[i] = track.angles[static_cast<std::size_t>(i)][a];
            }
            return TimeSeriesPlot::Series{QString::fromUtf8(toKey(a).data()).replace('_', ' '), c,
                                          std::move(y)};
        };
        rows.push_back(
            {tr("legs (deg)"),
             {series(JointAngle::RightHipFlexion, right), series(JointAngle::LeftHipFlexion, left),
              series(JointAngle::RightKneeFlexion, third),
              series(JointAngle::LeftKneeFlexion, fourth)}});
        rows.push_back({tr("arms (deg)"),
                        {series(JointAngle::RightElbowFlexion, right),
                         series(JointAngle::LeftElbowFlexion, left),
                         series(JointAngle::RightShoulderElevation, third),
                         series(JointAngle::LeftShoulderElevation, fourth)}});
        rows.push_back({tr("trunk, hips (deg)"),
                        {series(JointAngle::TrunkInclination, right),
                         series(JointAngle::TrunkLateralBend, left),
                         series(JointAngle::RightHipAbduction, third),
                         series(JointAngle::LeftHipAbduction, fourth)}});
    } else if (what == "difference") {
        if (!comparison_) {
            plot_->clear();
            statusBar()->showMessage(tr("Choose something to compare with in the toolbar."));
            return;
        }
        TimeSeriesPlot::Row row{tr("angle to the comparison (deg)"), {}};
        const auto& nodes = document_->session.nodes();
        const auto m = std::min(n, static_cast<qsizetype>(comparison_->size()));
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const Segment s = NodePlacement::segmentOf(nodes[k].entry.location);
            const std::vector<double> y =
                SegmentAngles::differenceDeg(track.poses, *comparison_, s);
            row.series.push_back({QString::fromUtf8(toKey(s).data()).replace('_', ' '),
                                  nodeColor(static_cast<int>(k)),
                                  QVector<double>(y.begin(), y.end())});
        }
        t.resize(m);
        rows.push_back(std::move(row));
    } else {
        // Each segment's long axis from the vertical, in its node's colour.
        const BodyModel model(document_->session.manifest().segmentLengths);
        TimeSeriesPlot::Row row{tr("inclination (deg)"), {}};
        const auto& nodes = document_->session.nodes();
        for (std::size_t k = 0; k < nodes.size(); ++k) {
            const Segment s = NodePlacement::segmentOf(nodes[k].entry.location);
            const std::vector<double> y = SegmentAngles::inclinationDeg(track.poses, model, s);
            row.series.push_back({QString::fromUtf8(toKey(s).data()).replace('_', ' '),
                                  nodeColor(static_cast<int>(k)),
                                  QVector<double>(y.begin(), y.end())});
        }
        rows.push_back(std::move(row));
    }
    plot_->setRows(t, rows);
    plot_->setCursor(timeline_->cursor());
}

void MainWindow::rememberRecent(const QString& folder)
{
    QSettings settings;
    QStringList recent = settings.value(kRecentKey).toStringList();
    recent.removeAll(folder);
    recent.prepend(folder);
    while (recent.size() > kMaxRecent) {
        recent.removeLast();
    }
    settings.setValue(kRecentKey, recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    recentMenu_->clear();
    const QStringList recent = QSettings().value(kRecentKey).toStringList();
    for (const QString& folder : recent) {
        recentMenu_->addAction(folder, this, [this, folder] { openSession(folder); });
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

} // namespace inertialab
