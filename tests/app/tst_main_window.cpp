// Drives the real workbench window under Xvfb as a user would.
#include "app/AnnotationWorkspace.h"
#include "app/EstimatorScores.h"
#include "app/MainWindow.h"
#include "app/ManualDialog.h"
#include "app/NodeTable.h"
#include "app/PoseWorkspace.h"
#include "app/SessionWarningsDialog.h"
#include "app/ShortcutListDialog.h"
#include "app/SyncReportDialog.h"
#include "app/VideoPanel.h"
#include "app/VideoWorkspace.h"
#include "app/WorkbenchDocument.h"
#include "core/analysis/SessionOrientationEvaluation.h"
#include "core/body/MountingSettings.h"
#include "core/body/NodePlacement.h"
#include "core/orientation/EstimatorRegistry.h"
#include "core/simulate/SessionSimulator.h"
#include "core/video/FrameCounterStamp.h"
#include "core/video/VideoMotionOnset.h"
#include "core/video/VideoReader.h"
#include "core/video/VideoSyncSettings.h"
#include "tests/support/GuiTestMain.h"
#include "tests/support/TestSessionWriter.h"
#include "widgets/AnnotationTrack.h"
#include "widgets/MountingPanel.h"
#include "widgets/NodePalette.h"
#include "widgets/SignalPlotWidget.h"
#include "widgets/TimeSeriesPlot.h"
#include "widgets/TimelineBar.h"
#include "widgets/TimelineController.h"
#include "widgets/VideoView.h"
#include "widgets/VtkSceneWidget.h"

#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolButton>
#include <QUndoStack>
#include <QUrl>
#include <QtTest>
#include <qcustomplot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "scene/BodyAvatar.h"
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <set>
#include <tuple>

using namespace inertialab;

namespace {

/// Distinct colours in an image, capped: a uniform (blank or failed) render has one.
int distinctColours(const QImage& image, int cap = 64)
{
    std::set<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3) {
        for (int x = 0; x < image.width(); x += 3) {
            colours.insert(image.pixel(x, y));
            if (static_cast<int>(colours.size()) >= cap) {
                return cap;
            }
        }
    }
    return static_cast<int>(colours.size());
}

/// The burned-in counter of the picture a video view paints; -1 when it cannot be read.
int counterShown(const VideoView* view)
{
    const QImage image = view->image().convertToFormat(QImage::Format_RGB888);
    if (image.isNull()) {
        return -1;
    }
    VideoFrame frame(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y) {
        std::memcpy(frame.pixel(0, y), image.constScanLine(y),
                    static_cast<std::size_t>(image.width()) * 3);
    }
    return FrameCounterStamp::read(frame).value_or(-1);
}

/// Waits until every camera paints the frame the cursor asks for.
bool videosSettle(const VideoPanel* panel)
{
    QElapsedTimer clock;
    clock.start();
    while (!panel->isSettled() && clock.elapsed() < 20000) {
        QTest::qWait(5);
    }
    return panel->isSettled();
}

/// Opens a session and waits until its body has been computed (or failed).
/// The avatar's joints that the 3D view does not show (projected outside it), by name.
QStringList jointsOutOfView(VtkSceneWidget* view)
{
    vtkRenderer* renderer = view->renderer();
    const int* size = renderer->GetRenderWindow()->GetSize();
    QStringList out;
    for (Segment s : kAllSegments) {
        const Eigen::Vector3d p = view->avatar()->segmentOrigin(s);
        renderer->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
        renderer->WorldToDisplay();
        const double* d = renderer->GetDisplayPoint();
        if (d[0] < 0 || d[1] < 0 || d[0] > size[0] || d[1] > size[1] || d[2] < 0 || d[2] > 1) {
            out << QString::fromUtf8(toKey(s).data());
        }
    }
    return out;
}

void openAndWaitForPose(MainWindow& w, const QString& folder);

/// The window at its default size, shown, with a session and its body.
void showWith(MainWindow& w, const QString& folder)
{
    w.resize(1600, 1000);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    openAndWaitForPose(w, folder);
}

/// The window at its default size, shown, with the demo session and its body.
void showDemo(MainWindow& w)
{
    showWith(w, qEnvironmentVariable("INERTIALAB_DEMO"));
}

void openAndWaitForPose(MainWindow& w, const QString& folder)
{
    QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
    QSignalSpy settled(w.poseWorkspace(), &PoseWorkspace::poseSettled);
    w.openSession(folder);
    QVERIFY2(loaded.count() > 0 || loaded.wait(60000),
             qPrintable("not loaded: " + w.statusBar()->currentMessage()));
    if (!w.poseWorkspace()->isPoseSettled()) {
        QVERIFY(settled.count() > 0 || settled.wait(120000));
    }
}

} // namespace

class TstMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("InertiaLabTests");
    }

    void threeDViewRenders()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(200);
        const QImage frame = w.sceneView()->grabFramebuffer();
        QVERIFY(frame.width() > 100);
        QVERIFY2(distinctColours(frame) > 8, "the 3D view's pixels are uniform");
    }

    void menusAndAbout()
    {
        MainWindow w;
        QStringList titles;
        for (QAction* a : w.menuBar()->actions()) {
            titles << a->text().remove('&');
        }
        QCOMPARE(titles, (QStringList{"File", "Edit", "View", "Playback", "Annotate", "Help"}));
        QVERIFY(w.findChild<QAction*>("actionOpenSession") != nullptr);
        QVERIFY(w.findChild<QAction*>("actionQuit") != nullptr);
        QVERIFY(w.findChild<QMenu*>("recentMenu") != nullptr);
        const QString about = MainWindow::aboutText();
        QVERIFY(about.contains("Qt " + QString(qVersion())));
        QVERIFY(about.contains("VTK 9.1"));
        QVERIFY(about.contains(QRegularExpression("FFmpeg \\d")));
    }

    void aRecordingCutOffMidLineOpensWithANote()
    {
        // Issue 21: a battery that died mid-write; the node list says so, the session opens.
        QTemporaryDir dir;
        const nlohmann::json manifest = test::TestSessionWriter::write(dir.path().toStdString());
        const std::filesystem::path file =
            dir.path().toStdString() /
            std::filesystem::path(manifest["nodes"][2]["data"].get<std::string>());
        const auto size = std::filesystem::file_size(file);
        std::filesystem::resize_file(file, size - 9);
        // And a node without its calibration: a warning too.
        nlohmann::json uncalibrated = manifest;
        uncalibrated["nodes"][0].erase("calibration");
        std::ofstream(dir.path().toStdString() + "/session.json") << uncalibrated.dump(2);
        MainWindow w;
        w.show();
        openAndWaitForPose(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        QVERIFY(w.poseWorkspace()->pose() != nullptr);
        QCOMPARE(w.nodeTable()->rowCount(), 3);
        QVERIFY(w.nodeTable()->item(0, 8)->text().isEmpty());
        const QString note = w.nodeTable()->item(2, 8)->text();
        QVERIFY2(note.contains("cut off mid-write"), qPrintable(note));
        QVERIFY(w.statusBar()->toolTip().contains("was cut off mid-write"));
        // Issue 21: warnings were only in that tooltip. A button opens them, in full.
        auto* warnings = w.findChild<QToolButton*>("warningsButton");
        QVERIFY(warnings != nullptr);
        QVERIFY(warnings->isVisible());
        // The session's (the cut-off line, the node without its calibration file), and the
        // body's once it is computed.
        const int count = static_cast<int>(w.document()->processed()->warnings.size() +
                                           w.poseWorkspace()->pose()->warnings.size());
        QVERIFY(count >= 2);
        QCOMPARE(warnings->text(), QString("%1 warnings").arg(count));
        QTest::mouseClick(warnings, Qt::LeftButton);
        auto* dialog = w.findChild<SessionWarningsDialog*>("sessionWarnings");
        QVERIFY(dialog != nullptr);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        QCOMPARE(dialog->list()->count(), count);
        QStringList listed;
        for (int i = 0; i < count; ++i) {
            listed << dialog->list()->item(i)->text();
        }
        QVERIFY(listed.join('\n').contains("was cut off mid-write"));
        QVERIFY(listed.join('\n').contains("has no calibration file"));
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            dialog->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                                "/session-warnings.png");
            w.statusBar()->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                                       "/status-warnings.png");
        }
        dialog->close();
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            w.nodeTable()->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                                       "/node-table-cut-off.png");
        }
    }

    void opensSessionAndScrubs()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 3, 12.0);
        MainWindow w;
        w.show();
        QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
        w.openSession(dir.path());
        QVERIFY(loaded.wait(20000));
        QCOMPARE(w.nodeTable()->rowCount(), 3);
        // Opening writes nothing: no report, no settings (issue 20).
        QVERIFY(!QFile::exists(dir.path() + "/processing/sync.json"));
        QVERIFY(!QFile::exists(dir.path() + "/processing/mounting.json"));
        QCOMPARE(w.nodeTable()->item(1, 1)->text(), QString("right upper arm"));
        QCOMPARE(w.nodeTable()->item(0, 2)->text(), QString("600"));
        // Nobody moves in this session: it is synchronized by the counters alone (issue 19:
        // quiet standing is a valid session), with a warning. Three nodes staggered by 0.4 s on
        // the same counter share 560 samples, 11.18 s.
        QVERIFY(w.document()->processed()->synced != nullptr);
        QVERIFY(w.statusBar()->toolTip().contains("no node moves"));
        QCOMPARE(w.poseWorkspace()->signalPlot()->graphPointCount(), 6 * 560);
        QCOMPARE(w.timeline()->range().duration(), TimeNs(559) * 20 * kNanosPerMilli);

        // Shortcuts work in the active window, as the user's is.
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        auto* slider = w.findChild<QSlider*>("timelineSlider");
        QVERIFY(slider->isEnabled());
        slider->setFocus();
        QTest::keyClick(slider, Qt::Key_PageUp);
        QCOMPARE(w.timeline()->cursor(), kNanosPerSecond);
        // Right is the window's "next frame": one sample, 20 ms, wherever the focus is.
        QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(w.timeline()->cursor(), kNanosPerSecond + 20 * kNanosPerMilli);
        const QString label = w.findChild<TimelineBar*>()->timeLabel()->text();
        QVERIFY2(label.startsWith("0:01.020 / 0:11.180") && label.endsWith("sample 51"),
                 qPrintable(label));
    }

    void demoSessionDrivesTheAvatar()
    {
        // Open the demo as a user would, let the body be computed, seek: the avatar's segments
        // stand where the PoseTrack puts them at that frame, and the plot's cursor follows.
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        openAndWaitForPose(w, qEnvironmentVariable("INERTIALAB_DEMO"));
        if (QTest::currentTestFailed()) {
            return;
        }
        QVERIFY2(w.poseWorkspace()->pose() != nullptr, qPrintable(w.statusBar()->currentMessage()));
        QCOMPARE(w.poseWorkspace()->poseEstimator(), QString("smoother"));
        const SessionPose& pose = *w.poseWorkspace()->pose();
        QCOMPARE(pose.pose.size(), w.document()->processed()->stream(0).size());
        for (const double seconds : {0.0, 12.34, 47.0}) {
            TimelineController* t = w.timeline();
            t->setCursor(t->range().begin + static_cast<TimeNs>(seconds * 1e9));
            const auto frame = static_cast<std::size_t>(std::lround(seconds * 50.0));
            QCOMPARE(w.poseWorkspace()->currentFrame(), static_cast<std::ptrdiff_t>(frame));
            const BodyAvatar* avatar = w.sceneView()->avatar();
            QVERIFY(avatar != nullptr);
            for (Segment s : kAllSegments) {
                const Eigen::Vector3d drawn = avatar->segmentOrigin(s);
                QVERIFY2((drawn - pose.pose.joints[frame][index(s)]).norm() < 1e-9,
                         qPrintable(QString("%1 at %2 s").arg(toKey(s).data()).arg(seconds)));
                // The joint spheres sit on the joints.
                if (const auto joint = avatar->jointSphere(s)) {
                    QVERIFY((*joint - pose.pose.joints[frame][index(s)]).norm() < 1e-9);
                }
            }
            QCOMPARE(w.poseWorkspace()->signalPlot()->cursorSeconds(), toSeconds(t->cursor()));
        }
        // The timeline shows the demo's rests and movements (ADL 10: some thirty phases).
        QVERIFY(w.timelineBar()->phaseStrip()->phases().size() > 10);
        // Every segment of the demo has a node but the head and feet, which follow.
        QVERIFY(w.sceneView()->avatar()->tracked(Segment::Trunk));
        QVERIFY(!w.sceneView()->avatar()->tracked(Segment::Head));
        QCOMPARE(w.sceneView()->avatar()->nodeCount(), std::size_t(10));
        const QImage frame = w.sceneView()->grabFramebuffer();
        QVERIFY(distinctColours(frame) > 16);

        // The user picks the joint angles: three stacked rows over the whole session, the
        // cursor in them; a click on the plot seeks there.
        auto* choice = w.findChild<QComboBox*>("nodeChoice");
        const int joints = choice->findData("joints");
        QVERIFY(joints > 0);
        choice->setCurrentIndex(joints);
        TimeSeriesPlot* plot = w.poseWorkspace()->signalPlot();
        QCOMPARE(plot->rowCount(), 3);
        QCOMPARE(plot->graphPointCount(), 12 * static_cast<int>(pose.pose.size()));
        QCOMPARE(plot->cursorSeconds(), toSeconds(w.timeline()->cursor()));
        plot->plot()->replot();
        const double target = toSeconds(w.timeline()->range().begin) + 30.0;
        const int x = plot->pixelOf(target);
        const QPoint at(x, plot->plot()->height() / 4);
        QTest::mouseClick(plot->plot(), Qt::LeftButton, {}, at);
        const double landed = toSeconds(w.timeline()->cursor());
        const double perPixel =
            std::abs(target - (toSeconds(w.timeline()->range().begin) + 30.0 - 1.0)) /
            std::max(1, std::abs(x - plot->pixelOf(target - 1.0)));
        QVERIFY2(std::abs(landed - target) <= 1.5 * perPixel,
                 qPrintable(QString("%1 vs %2").arg(landed).arg(target)));
        const int inclination = choice->findData("inclination");
        choice->setCurrentIndex(inclination);
        QCOMPARE(plot->rowCount(), 1);
        QCOMPARE(plot->graphPointCount(), 10 * static_cast<int>(pose.pose.size()));
    }

    void aFullBodySessionDrawsItsHandsAndPlotsItsWrists()
    {
        // Fifteen nodes, one on every segment, reaching forward: the avatar's hands are
        // tracked, and the joint angles gain a fourth row, the ankles and the wrists.
        QTemporaryDir dir;
        SimulationOptions o;
        o.adl = 6;
        o.repetitions = 1;
        o.locations = {kFullBodyLocations.begin(), kFullBodyLocations.end()};
        SessionSimulator(o).write(dir.path().toStdString());
        MainWindow w;
        showWith(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        const BodyAvatar* avatar = w.sceneView()->avatar();
        QCOMPARE(avatar->nodeCount(), std::size_t(15));
        for (Segment s : kAllSegments) {
            QVERIFY2(avatar->tracked(s), toKey(s).data());
        }
        auto* choice = w.findChild<QComboBox*>("nodeChoice");
        choice->setCurrentIndex(choice->findData("joints"));
        TimeSeriesPlot* plot = w.poseWorkspace()->signalPlot();
        QCOMPARE(plot->rowCount(), 4);
        const std::size_t frames = w.poseWorkspace()->pose()->pose.size();
        QCOMPARE(plot->graphPointCount(), 16 * static_cast<int>(frames));
    }

    void dockLayoutIsKeptBetweenRuns()
    {
        // Hide a dock and close the window: the next window, restoring the layout as the
        // application does at start, has it hidden too.
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            auto* nodes = w.findChild<QDockWidget*>("nodesDock");
            QVERIFY(nodes && nodes->isVisible());
            nodes->hide();
            QVERIFY(w.close());
        }
        MainWindow again;
        again.restoreLayout();
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(!again.findChild<QDockWidget*>("nodesDock")->isVisible());
        again.findChild<QDockWidget*>("nodesDock")->show();
        QVERIFY(again.close()); // and leave it as it was for the other tests
    }

    void openingCanBeCancelled()
    {
        // Cancel while the nodes are being read: no session, the window keeps working.
        // The window is on screen first: mapped later (on a busy machine), the pointer's
        // arrival over a tool button would send a status tip that clears the status bar's
        // message, as it does for a user who moves the mouse.
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy failed(&w, &MainWindow::sessionFailed);
        QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
        QSignalSpy messages(w.statusBar(), &QStatusBar::messageChanged);
        w.openSession(qEnvironmentVariable("INERTIALAB_DEMO"));
        auto* cancel = w.findChild<QPushButton*>("cancelButton");
        QVERIFY(cancel->isVisible());
        cancel->click();
        QVERIFY(failed.count() > 0 || failed.wait(30000));
        QCOMPARE(failed.first().first().toString(), QString("cancelled"));
        QCOMPARE(loaded.count(), 0);
        QVERIFY(w.document()->processed() == nullptr);
        QVERIFY(!cancel->isVisible());
        // The status bar said so (whatever came after it).
        bool said = false;
        for (const QList<QVariant>& m : messages) {
            said = said || m.first().toString().contains("was cancelled");
        }
        QVERIFY(said);
    }

    void dropsASessionJson()
    {
        // Dropping a session's session.json on the window opens that session.
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 2, 6.0);
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
        QMimeData data;
        data.setUrls({QUrl::fromLocalFile(dir.filePath("session.json"))});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, {});
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, {});
        QApplication::sendEvent(&w, &drop);
        QVERIFY(loaded.wait(20000));
        QVERIFY(w.windowTitle().contains(dir.path()));
        QCOMPARE(w.nodeTable()->rowCount(), 2);
    }

    void avatarMatchesItsBaselineImage()
    {
        // The demo's body at 0:30 (seated), drawn alone at a fixed size from the front, against
        // a stored image. Software rendering varies a little between Mesa builds: allowed, a
        // mean difference of 2 levels per channel and 2 % of pixels off by more than 48; a
        // missing limb or a wrong pose changes far more. INERTIALAB_UPDATE_BASELINES=1 writes
        // the baseline instead (look at it before committing).
        MainWindow w;
        openAndWaitForPose(w, qEnvironmentVariable("INERTIALAB_DEMO"));
        if (QTest::currentTestFailed()) {
            return;
        }
        const SessionPose& pose = *w.poseWorkspace()->pose();
        const BodyModel model(w.document()->processed()->session.manifest().segmentLengths);
        std::array<bool, kSegmentCount> tracked{};
        for (Segment s : kAllSegments) {
            tracked[index(s)] = pose.pose.tracked(s);
        }
        std::vector<BodyLocation> locations;
        for (const SessionNode& node : w.document()->processed()->session.nodes()) {
            locations.push_back(node.entry.location);
        }
        const auto boxes = BodyAvatar::boxesFor(locations, model, pose.mounts);
        VtkSceneWidget view;
        view.setFixedSize(480, 360);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.showBody(model, tracked, boxes);
        view.setPose(pose.pose.poses[1500]);
        view.setCameraPreset(VtkSceneWidget::CameraPreset::Front);
        const QImage shot = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const QString baseline =
            qEnvironmentVariable("INERTIALAB_BASELINES") + "/avatar-demo-30s.png";
        if (qEnvironmentVariableIsSet("INERTIALAB_UPDATE_BASELINES")) {
            QVERIFY(shot.save(baseline));
            QSKIP("baseline written");
        }
        const QImage expected = QImage(baseline).convertToFormat(QImage::Format_RGB32);
        QVERIFY2(!expected.isNull(), qPrintable(baseline));
        QCOMPARE(shot.size(), expected.size());
        double sum = 0;
        int far = 0;
        for (int y = 0; y < shot.height(); ++y) {
            for (int x = 0; x < shot.width(); ++x) {
                const QRgb a = shot.pixel(x, y);
                const QRgb b = expected.pixel(x, y);
                const int d =
                    std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                              std::abs(qBlue(a) - qBlue(b))});
                sum += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
                       std::abs(qBlue(a) - qBlue(b));
                far += d > 48 ? 1 : 0;
            }
        }
        const double pixels = static_cast<double>(shot.width()) * shot.height();
        const double mean = sum / (3.0 * pixels);
        if (mean >= 2.0 || far >= 0.02 * pixels) {
            shot.save(QDir::temp().filePath("avatar-demo-30s.actual.png"));
        }
        QVERIFY2(mean < 2.0, qPrintable(QString("mean difference %1").arg(mean)));
        QVERIFY2(far < 0.02 * pixels, qPrintable(QString("%1 pixels far off").arg(far)));
        // The test can fail: the same view one second later (standing up) is far off.
        view.setPose(pose.pose.poses[1850]);
        const QImage later = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        int moved = 0;
        for (int y = 0; y < later.height(); ++y) {
            for (int x = 0; x < later.width(); ++x) {
                moved += later.pixel(x, y) != expected.pixel(x, y) ? 1 : 0;
            }
        }
        QVERIFY2(moved > 0.02 * pixels, qPrintable(QString::number(moved)));
    }

    void keyboardHabitsOfVideoTools()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 3, 12.0);
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
        w.openSession(dir.path());
        QVERIFY(loaded.wait(20000));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        TimelineController* t = w.timeline();
        const TimeNs begin = t->range().begin;
        QWidget* focus = w.sceneView();
        focus->setFocus();
        QTest::keyClick(focus, Qt::Key_Right);
        QCOMPARE(t->cursor(), begin + 20 * kNanosPerMilli);
        QTest::keyClick(focus, Qt::Key_Right, Qt::ShiftModifier);
        QCOMPARE(t->cursor(), begin + 1020 * kNanosPerMilli);
        QTest::keyClick(focus, Qt::Key_Left);
        QCOMPARE(t->cursor(), begin + kNanosPerSecond);
        QTest::keyClick(focus, Qt::Key_Left, Qt::ShiftModifier);
        QCOMPARE(t->cursor(), begin);
        QTest::keyClick(focus, Qt::Key_End);
        QCOMPARE(t->cursor(), t->range().end);
        QTest::keyClick(focus, Qt::Key_Home);
        QCOMPARE(t->cursor(), begin);
        // Space plays in real time and pauses.
        QElapsedTimer wall;
        QTest::keyClick(focus, Qt::Key_Space);
        wall.start();
        QVERIFY(t->isPlaying());
        QTest::qWait(500);
        QTest::keyClick(focus, Qt::Key_Space);
        const double elapsed = static_cast<double>(wall.elapsed()) / 1000.0;
        QVERIFY(!t->isPlaying());
        // Real time: what the wall clock says passed, up to a tick either side.
        const double played = toSeconds(t->cursor() - begin);
        QVERIFY2(played > 0.5 * elapsed && played <= elapsed + 0.05,
                 qPrintable(QString("%1 played in %2").arg(played).arg(elapsed)));
        // J K L: L plays forwards, again twice as fast; K stops; J plays backwards.
        QTest::keyClick(focus, Qt::Key_L);
        QVERIFY(t->isPlaying());
        QCOMPARE(t->speed(), 1.0);
        QTest::keyClick(focus, Qt::Key_L);
        QCOMPARE(t->speed(), 2.0);
        QTest::keyClick(focus, Qt::Key_K);
        QVERIFY(!t->isPlaying());
        const TimeNs before = t->cursor();
        QTest::keyClick(focus, Qt::Key_J);
        QVERIFY(t->isPlaying());
        QCOMPARE(t->speed(), -1.0);
        QTest::qWait(300);
        QTest::keyClick(focus, Qt::Key_K);
        QVERIFY(t->cursor() < before);
        // The play button shows the state and toggles it.
        auto* bar = w.timelineBar();
        bar->playButton()->click();
        QVERIFY(t->isPlaying());
        bar->playButton()->click();
        QVERIFY(!t->isPlaying());
        // Zoom in around the cursor, loop the visible range: playback wraps inside it.
        t->setCursor(begin + 6 * kNanosPerSecond);
        bar->findChild<QToolButton*>("zoomIn")->click();
        bar->findChild<QToolButton*>("zoomIn")->click();
        const TimeRange view = bar->view();
        QVERIFY2(view.duration() < 4 * kNanosPerSecond && view.contains(t->cursor()),
                 qPrintable(QString::number(toSeconds(view.duration()))));
        bar->loopButton()->click();
        QVERIFY(t->loop().has_value());
        t->setSpeed(4.0);
        t->play();
        QTest::qWait(1500); // 6 s of session time at 4x: more than the loop
        t->pause();
        QVERIFY(view.contains(t->cursor()));
        bar->loopButton()->click();
        QVERIFY(!t->loop().has_value());
        bar->findChild<QToolButton*>("zoomOut")->click();
        QVERIFY(bar->view().duration() > view.duration());
    }

    void theEstimatorsDockScoresEveryEstimator()
    {
        // Issue 21: the estimators looked the same in the workbench while the command line
        // ranks them. The dock shows each one's inclination error per node against the truth:
        // the figures of benchmark sessions, from the estimator's own orientations.
        MainWindow w;
        showDemo(w);
        if (QTest::currentTestFailed()) {
            return;
        }
        EstimatorScores* scores = w.estimatorScores();
        QSignalSpy settled(scores, &EstimatorScores::settled);
        w.findChild<QDockWidget*>("estimatorsDock")->raise();
        // (Already computed if the dock was up while the session opened.)
        QVERIFY(scores->isSettled() || settled.wait(120000));
        QTableWidget* table = scores->table();
        std::vector<std::string> ids; // as the menu lists them
        for (const EstimatorRegistry::Choice& c : EstimatorRegistry::choices()) {
            const auto principal = EstimatorRegistry::ids();
            if (std::find(principal.begin(), principal.end(), c.id) != principal.end()) {
                ids.push_back(c.id);
            }
        }
        QCOMPARE(table->columnCount(), static_cast<int>(ids.size()));
        QCOMPARE(table->rowCount(), 11); // ten nodes and the mean
        QVERIFY2(scores->caption()->text().contains("ground truth"),
                 qPrintable(scores->caption()->text()));
        const auto data = SessionOrientationEvaluation::prepare(
            qEnvironmentVariable("INERTIALAB_DEMO").toStdString());
        std::map<std::string, double> mean;
        for (std::size_t c = 0; c < ids.size(); ++c) {
            const auto expected = SessionOrientationEvaluation::score(data, ids[c]);
            double sum = 0;
            for (std::size_t r = 0; r < expected.size(); ++r) {
                const double shown =
                    table->item(static_cast<int>(r), static_cast<int>(c))->text().toDouble();
                QVERIFY2(std::abs(shown - expected[r].inclinationRmseDeg) < 0.006,
                         qPrintable(QString("%1 node %2: %3 shown, %4 computed")
                                        .arg(QString::fromStdString(ids[c]))
                                        .arg(r)
                                        .arg(shown)
                                        .arg(expected[r].inclinationRmseDeg)));
                sum += expected[r].inclinationRmseDeg;
            }
            mean[ids[c]] = table->item(10, static_cast<int>(c))->text().toDouble();
            QVERIFY(std::abs(mean[ids[c]] - sum / 10.0) < 0.006);
        }
        qInfo("mean inclination RMSE: smoother %.2f, filter %.2f, optimal %.2f, exact %.2f, "
              "single %.2f deg",
              mean["smoother"], mean["filter"], mean["optimal"], mean["exact"], mean["single"]);
        QVERIFY(mean["smoother"] < mean["single"]);
        // Each header says in words what the estimator is.
        QVERIFY(!table->horizontalHeaderItem(0)->toolTip().isEmpty());
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            scores->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                                "/estimator-scores.png");
        }
    }

    void withoutTruthTheEstimatorsAreComparedToTheOneShown()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 3, 12.0);
        MainWindow w;
        w.show();
        openAndWaitForPose(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        EstimatorScores* scores = w.estimatorScores();
        QSignalSpy settled(scores, &EstimatorScores::settled);
        w.findChild<QDockWidget*>("estimatorsDock")->raise();
        // (Already computed if the dock was up while the session opened.)
        QVERIFY(scores->isSettled() || settled.wait(60000));
        QVERIFY2(scores->caption()->text().contains("Without ground truth"),
                 qPrintable(scores->caption()->text()));
        QCOMPARE(scores->table()->horizontalHeaderItem(0)->text(),
                 QString("Smoother (whole recording)"));
        QCOMPARE(scores->table()->item(3, 0)->text(), QString("0.00")); // itself
    }

    void savesTheViewAndThePlotsAsImages()
    {
        // Issue 21: nothing left the window but clips. The 3D view as PNG, the plots as SVG
        // (vector) or PNG, from the File menu and the plot's context menu.
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 3, 12.0);
        MainWindow w;
        showWith(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        QTRY_VERIFY(w.sceneView()->renderCount() > 0);
        QTemporaryDir out;
        const QString view = out.filePath("view.png");
        QCOMPARE(w.saveSceneImage(view), QString());
        // The file holds the view's picture, pixel for pixel.
        QCOMPARE(QImage(view).convertToFormat(QImage::Format_RGB32),
                 w.sceneView()->grabFramebuffer().convertToFormat(QImage::Format_RGB32));

        const QString svg = out.filePath("signals.svg");
        QCOMPARE(w.savePlotImage(svg), QString());
        QFile file(svg);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray text = file.readAll();
        QVERIFY(text.contains("<svg"));
        QVERIFY(text.contains("<polyline") || text.contains("<path"));
        QVERIFY2(text.contains("time (s)"), "the axis labels are text in the SVG");
        const QString png = out.filePath("signals.png");
        QCOMPARE(w.savePlotImage(png), QString());
        QCustomPlot* plot = w.poseWorkspace()->signalPlot()->plot();
        QCOMPARE(QImage(png).size(), plot->size() * 2); // twice the screen's pixels
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            const QString shots = qEnvironmentVariable("INERTIALAB_TEST_SHOTS");
            QFile::remove(shots + "/saved-signals.svg");
            QFile::copy(svg, shots + "/saved-signals.svg");
            QFile::remove(shots + "/saved-view.png");
            QFile::copy(view, shots + "/saved-view.png");
        }

        // A suffix it does not write, or a folder it cannot, is a sentence; nothing is left.
        QVERIFY(w.savePlotImage(out.filePath("signals.jpg")).contains(".svg or .png"));
        const QString nowhere = out.filePath("no/such/folder/view.png");
        QVERIFY(w.saveSceneImage(nowhere).contains(nowhere));
        QVERIFY(QDir(out.path()).entryList(QDir::Files).size() == 3);

        auto* action = w.findChild<QAction*>("actionSavePlotImage");
        QVERIFY(action != nullptr);
        QVERIFY(plot->actions().contains(action));
        QVERIFY(w.findChild<QAction*>("actionSaveSceneImage") != nullptr);
    }

    void helpListsTheKeysAndShowsTheManual()
    {
        // Issue 21: Help has the keyboard shortcuts (read from the actions) and the manual.
        MainWindow w;
        w.show();
        w.findChild<QAction*>("actionShortcuts")->trigger();
        auto* list = w.findChild<ShortcutListDialog*>();
        QVERIFY(list != nullptr && list->isVisible());
        QMap<QString, QString> keys;
        for (int r = 0; r < list->table()->rowCount(); ++r) {
            keys[list->table()->item(r, 1)->text()] = list->table()->item(r, 0)->text();
        }
        QCOMPARE(keys.value("Play / pause"), QString("Space"));
        QCOMPARE(keys.value("Mark in"), QString("I"));
        QVERIFY(keys.value("Zoom in (timeline and plots)").contains("+"));
        QVERIFY(keys.size() > 20);
        w.findChild<QAction*>("actionManual")->trigger();
        auto* manual = w.findChild<ManualDialog*>();
        QVERIFY(manual != nullptr && manual->isVisible());
        QVERIFY(manual->browser()->toPlainText().contains("Timeline and keyboard"));
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            list->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") + "/shortcuts.png");
            manual->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") + "/manual.png");
        }
    }

    void theDefaultLayoutWorksOnALaptopScreen()
    {
        // Issue 21: at 1366x768 axis labels overlapped, videos were 125 px tall, legends
        // covered data. The docks take shares of the window; labels and legends fit.
        MainWindow w;
        w.resize(1366, 768);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        openAndWaitForPose(w, qEnvironmentVariable("INERTIALAB_DEMO"));
        if (QTest::currentTestFailed()) {
            return;
        }
        QTest::qWait(100); // the docks settle
        QVERIFY2(w.sceneView()->height() >= w.height() / 2,
                 qPrintable(QString::number(w.sceneView()->height())));
        VideoPanel* video = w.videoWorkspace()->panel();
        qInfo("3D view %d px, video panes %d px, video dock %d px tall", w.sceneView()->height(),
              video->view(0)->height(), video->height());
        QVERIFY2(video->view(0)->height() >= 150,
                 qPrintable(QString::number(video->view(0)->height())));
        QCustomPlot* qcp = w.poseWorkspace()->signalPlot()->plot();
        qcp->replot();
        const int line = qcp->fontMetrics().height();
        for (int r = 0; r < qcp->axisRectCount(); ++r) {
            QCPAxisRect* rect = qcp->axisRect(r);
            // Every value label has its line of the row's height.
            const int labels = static_cast<int>(rect->axis(QCPAxis::atLeft)->tickVector().size());
            QVERIFY2(labels * line <= rect->rect().height(),
                     qPrintable(QString("row %1: %2 labels in %3 px")
                                    .arg(r)
                                    .arg(labels)
                                    .arg(rect->rect().height())));
            // The legend beside the row, not over its curves.
            auto* legend = qobject_cast<QCPLegend*>(qcp->plotLayout()->element(r, 1));
            QVERIFY(legend != nullptr);
            QVERIFY(!legend->outerRect().intersects(rect->rect()));
        }
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            w.screenshot().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                                "/laptop-1366x768.png");
        }
    }

    void theTimelineThePlotsAndTheTrackShowOneRange()
    {
        // Issue 21: + and - zoom the timeline, the plots and the annotation track together; a
        // plot zoomed with the wheel sets the timeline; playing past the range takes the plots
        // along; a click on the slider seeks there.
        MainWindow w;
        showDemo(w);
        if (QTest::currentTestFailed()) {
            return;
        }
        TimelineController* t = w.timeline();
        TimelineBar* bar = w.timelineBar();
        TimeSeriesPlot* plot = w.poseWorkspace()->signalPlot();
        auto shown = [plot] {
            const QCPRange r = plot->plot()->axisRect(0)->axis(QCPAxis::atBottom)->range();
            return std::pair{r.lower, r.upper};
        };
        auto same = [&](TimeRange v) {
            const auto [lo, hi] = shown();
            return std::abs(lo - toSeconds(v.begin)) < 1e-3 &&
                   std::abs(hi - toSeconds(v.end)) < 1e-3 &&
                   w.annotations()->track()->view().begin == v.begin &&
                   w.annotations()->track()->view().end == v.end;
        };
        const TimeRange all = t->range();
        t->setCursor(all.begin + 30 * kNanosPerSecond);
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QWidget* focus = w.sceneView();
        focus->setFocus();
        QTest::keyClick(focus, Qt::Key_Plus);
        QTest::keyClick(focus, Qt::Key_Plus, Qt::ShiftModifier); // as Shift+= types it
        QCOMPARE(bar->view().duration(), all.duration() / 4);
        QVERIFY(same(bar->view()));
        QTest::keyClick(focus, Qt::Key_Minus);
        QCOMPARE(bar->view().duration(), all.duration() / 2);
        QVERIFY(same(bar->view()));

        // The wheel over the plot: the timeline takes the plot's range.
        QCustomPlot* qcp = plot->plot();
        const QPoint at = qcp->axisRect(0)->rect().center();
        QWheelEvent wheel(at, qcp->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(qcp, &wheel);
        QVERIFY2(bar->view().duration() < all.duration() / 2,
                 qPrintable(QString::number(toSeconds(bar->view().duration()))));
        QVERIFY(same(bar->view()));

        // Past the end of the range: the plots follow the cursor.
        const TimeRange before = bar->view();
        t->setCursor(before.end + 2 * kNanosPerSecond);
        QVERIFY(bar->view().begin > before.begin);
        QVERIFY(same(bar->view()));
        const auto [lo, hi] = shown();
        QVERIFY(lo <= toSeconds(t->cursor()) && toSeconds(t->cursor()) <= hi);

        // A click three quarters along the slider seeks there (it paged by 1 s).
        QSlider* slider = bar->slider();
        const TimeRange view = bar->view();
        QTest::mouseClick(slider, Qt::LeftButton, {},
                          QPoint(slider->width() * 3 / 4, slider->height() / 2));
        const double along = toSeconds(t->cursor() - view.begin) / toSeconds(view.duration());
        QVERIFY2(std::abs(along - 0.75) < 0.05, qPrintable(QString::number(along)));
    }

    void theCameraKeepsTheAvatarInView()
    {
        // Issue 21: Follow is on by default and remembered; it centres the avatar however far
        // it walked; Reset frames the whole body wherever it is; another hip motion re-frames.
        QSettings().remove("view/follow");
        struct FollowBackOn { // whatever happens below, the next tests find the default
            ~FollowBackOn() { QSettings().remove("view/follow"); }
        } followBackOn;
        MainWindow w;
        showDemo(w);
        if (QTest::currentTestFailed()) {
            return;
        }
        QAction* follow = w.findChild<QAction*>("cameraFollow");
        QVERIFY(follow != nullptr && follow->isChecked());
        QVERIFY(w.sceneView()->follows());
        VtkSceneWidget* view = w.sceneView();
        TimelineController* t = w.timeline();
        const Eigen::Vector3d start = view->avatar()->segmentOrigin(Segment::Pelvis);
        // The moment the hip is farthest from where it started.
        const PoseTrack& track = w.poseWorkspace()->pose()->pose;
        std::size_t farthest = 0;
        for (std::size_t i = 0; i < track.size(); ++i) {
            if ((track.poses[i].root - track.poses[0].root).head<2>().norm() >
                (track.poses[farthest].root - track.poses[0].root).head<2>().norm()) {
                farthest = i;
            }
        }
        t->setCursor(t->range().begin + static_cast<TimeNs>(std::llround(
                                            static_cast<double>(farthest) * 1e9 / track.rateHz)));
        const double walked =
            (view->avatar()->segmentOrigin(Segment::Pelvis) - start).head<2>().norm();
        qInfo("the hip is %.2f m from where it started", walked);
        QVERIFY(walked > 1.0); // far enough that a camera left behind loses it
        QVERIFY2(jointsOutOfView(view).isEmpty(), qPrintable(jointsOutOfView(view).join(' ')));

        // Off: remembered for the next window; the camera stays where it is.
        follow->trigger();
        QVERIFY(!view->follows());
        t->setCursor(t->range().begin);
        {
            MainWindow next;
            QVERIFY(!next.findChild<QAction*>("cameraFollow")->isChecked());
        }
        t->setCursor(t->range().begin + (t->range().end - t->range().begin) * 9 / 10);
        w.findChild<QAction*>("actionResetCamera")->trigger();
        QVERIFY2(jointsOutOfView(view).isEmpty(), qPrintable(jointsOutOfView(view).join(' ')));
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            w.screenshot().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                                "/camera-reset.png");
        }

        // Another hip motion: the body moves, and the view follows it there.
        auto* root = w.findChild<QComboBox*>("rootChoice");
        QSignalSpy settled(w.poseWorkspace(), &PoseWorkspace::poseSettled);
        root->setCurrentIndex(root->findData("fixed"));
        emit root->activated(root->currentIndex());
        QVERIFY(settled.wait(60000));
        QVERIFY2(jointsOutOfView(view).isEmpty(), qPrintable(jointsOutOfView(view).join(' ')));
        follow->trigger(); // back on, as the other tests expect
        QVERIFY(QSettings().value("view/follow").toBool());
    }

    void switchingTheEstimatorRecomputesTheBody()
    {
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        openAndWaitForPose(w, qEnvironmentVariable("INERTIALAB_DEMO"));
        if (QTest::currentTestFailed()) {
            return;
        }
        QVERIFY(w.poseWorkspace()->pose() != nullptr);
        TimelineController* t = w.timeline();
        t->setCursor(t->range().begin + 60 * kNanosPerSecond);
        const BodyPose before = w.poseWorkspace()->pose()->pose.poses[static_cast<std::size_t>(
            w.poseWorkspace()->currentFrame())];
        // The toolbar's choice, as a user picks it.
        QComboBox* choice = w.poseWorkspace()->estimatorChoice();
        const int single = choice->findData("single");
        QVERIFY(single >= 0);
        QSignalSpy settled(w.poseWorkspace(), &PoseWorkspace::poseSettled);
        choice->setCurrentIndex(single);
        emit choice->activated(single);
        QVERIFY(settled.wait(60000));
        QCOMPARE(w.poseWorkspace()->poseEstimator(), QString("single"));
        // The thesis's single-order integration drifts: after a minute some segment is turned
        // by more than a degree (the positions say little: the floor holds both bodies), and
        // the avatar shows the new track at the same frame.
        const auto frame = static_cast<std::size_t>(w.poseWorkspace()->currentFrame());
        const BodyPose& after = w.poseWorkspace()->pose()->pose.poses[frame];
        double turned = 0;
        for (Segment s : kAllSegments) {
            turned = std::max(turned, before[s].angularDistance(after[s]));
        }
        QVERIFY2(turned > 1.0 * std::numbers::pi / 180.0, qPrintable(QString::number(turned)));
        const Eigen::Vector3d moved =
            w.sceneView()->avatar()->segmentOrigin(Segment::RightLowerArm);
        QVERIFY(
            (moved - w.poseWorkspace()->pose()->pose.joints[frame][index(Segment::RightLowerArm)])
                .norm() < 1e-9);
    }

    void theWorkbenchShowsWhatThePipelineComputes()
    {
        // The window's body, switched to another estimator and back (so from the session's
        // cache), is bit for bit what the pipeline computes from scratch for the same settings:
        // the command line's export-clip starts from that same call.
        const QString demo = qEnvironmentVariable("INERTIALAB_DEMO");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        openAndWaitForPose(w, demo);
        if (QTest::currentTestFailed()) {
            return;
        }
        QSignalSpy settled(w.poseWorkspace(), &PoseWorkspace::poseSettled);
        w.poseWorkspace()->setEstimator("filter");
        QVERIFY(settled.wait(60000));
        w.poseWorkspace()->setEstimator("smoother");
        QVERIFY(settled.wait(60000));
        QVERIFY(w.poseWorkspace()->pose() != nullptr);
        SessionPoseOptions options;
        options.estimator = "smoother";
        options.root = w.findChild<QComboBox*>("rootChoice")->currentData().toString() == "feet"
                           ? RootMotion::FootContact
                           : RootMotion::FixedHip;
        options.corrections =
            MountingSettings::load(MountingSettings::pathIn(demo.toStdString())).corrections;
        const ProcessedSession fresh =
            ProcessedSession::open(demo.toStdString(), {}, {}, nullptr, false);
        const SessionPose direct =
            SessionPose::run(fresh.requireSynced(), fresh.session.manifest(), options);
        const PoseTrack& shown = w.poseWorkspace()->pose()->pose;
        QCOMPARE(shown.size(), direct.pose.size());
        for (std::size_t i = 0; i < shown.size(); ++i) {
            for (std::size_t s = 0; s < kSegmentCount; ++s) {
                QVERIFY(shown.joints[i][s] == direct.pose.joints[i][s]);
                QVERIFY(shown.poses[i].orientation[s].coeffs() ==
                        direct.pose.poses[i].orientation[s].coeffs());
            }
        }
    }

    void groundTruthGhostAndItsDifference()
    {
        // The demo is simulated: the truth is offered as the ghost; overlaid it stands where
        // the avatar stands, side by side 1 m to its right; the difference plot shows the
        // angle between the two per segment, small with the smoother.
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        openAndWaitForPose(w, qEnvironmentVariable("INERTIALAB_DEMO"));
        if (QTest::currentTestFailed()) {
            return;
        }
        // Before there is a comparison, its plot says what to do instead of staying blank.
        auto* choice = w.findChild<QComboBox*>("nodeChoice");
        choice->setCurrentIndex(choice->findData("difference"));
        QVERIFY2(w.poseWorkspace()->signalPlot()->hint().contains("Compare"),
                 qPrintable(w.poseWorkspace()->signalPlot()->hint()));
        choice->setCurrentIndex(0);
        QVERIFY(w.poseWorkspace()->signalPlot()->hint().isEmpty());

        QComboBox* compare = w.poseWorkspace()->compareChoice();
        const int truth = compare->findData("truth");
        QVERIFY(truth > 0);
        QSignalSpy settled(w.poseWorkspace(), &PoseWorkspace::comparisonSettled);
        compare->setCurrentIndex(truth);
        emit compare->activated(truth);
        QVERIFY(settled.wait(60000));
        QVERIFY(w.poseWorkspace()->comparison() != nullptr);
        QCOMPARE(w.poseWorkspace()->comparison()->size(), w.poseWorkspace()->pose()->pose.size());
        TimelineController* t = w.timeline();
        t->setCursor(t->range().begin + 40 * kNanosPerSecond);
        const BodyAvatar* ghost = w.sceneView()->ghost();
        QVERIFY(ghost->isVisible());
        const Eigen::Vector3d hip = w.sceneView()->avatar()->segmentOrigin(Segment::Pelvis);
        QVERIFY((ghost->segmentOrigin(Segment::Pelvis) - hip).norm() < 1e-9);
        w.poseWorkspace()->setSideBySide(true);
        QVERIFY((ghost->segmentOrigin(Segment::Pelvis) - hip - Eigen::Vector3d(0, -1, 0)).norm() <
                1e-9);
        choice->setCurrentIndex(choice->findData("difference"));
        TimeSeriesPlot* plot = w.poseWorkspace()->signalPlot();
        QCOMPARE(plot->rowCount(), 1);
        QCOMPARE(plot->graphPointCount(),
                 10 * static_cast<int>(w.poseWorkspace()->pose()->pose.size()));
        // Small with the smoother: a few degrees on average over the segments and frames.
        double sum = 0;
        int count = 0;
        for (int g = 0; g < plot->plot()->graphCount(); ++g) {
            for (auto it = plot->plot()->graph(g)->data()->constBegin();
                 it != plot->plot()->graph(g)->data()->constEnd(); ++it) {
                sum += it->value;
                ++count;
            }
        }
        QVERIFY2(sum / count < 5.0, qPrintable(QString::number(sum / count)));
        // "nothing" hides the ghost.
        compare->setCurrentIndex(0);
        emit compare->activated(0);
        QVERIFY(w.sceneView()->ghost() == nullptr || !w.sceneView()->ghost()->isVisible());
    }

    void mountingCorrectionFollowsUndoesAndSaves()
    {
        // A copy of the demo: saving writes into the session's processing folder.
        QTemporaryDir dir;
        std::filesystem::copy(qEnvironmentVariable("INERTIALAB_DEMO").toStdString(),
                              dir.path().toStdString(), std::filesystem::copy_options::recursive);
        std::filesystem::remove_all(dir.path().toStdString() + "/processing");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        openAndWaitForPose(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        int back = -1;
        for (const SessionNode& n : w.document()->processed()->session.nodes()) {
            back = n.entry.location == BodyLocation::Back ? n.entry.id : back;
        }
        QVERIFY(back > 0);
        TimelineController* t = w.timeline();
        t->setCursor(t->range().begin + 20 * kNanosPerSecond);
        const Eigen::Vector3d neck = w.sceneView()->avatar()->segmentOrigin(Segment::Head);
        QSignalSpy settled(w.poseWorkspace(), &PoseWorkspace::poseSettled);
        // Type a pitch for the back node: the trunk leans, the neck moves.
        MountingPanel* panel = w.poseWorkspace()->mountingPanel();
        panel->spinBoxes(back)[1]->setValue(10.0);
        QVERIFY(settled.wait(30000));
        const Eigen::Vector3d leaned = w.sceneView()->avatar()->segmentOrigin(Segment::Head);
        QVERIFY2((leaned - neck).norm() > 0.05,
                 qPrintable(QString::number((leaned - neck).norm())));
        QCOMPARE(w.document()->settings().corrections.at(back).pitchDeg, 10.0);
        QVERIFY(w.windowTitle().endsWith(" *"));
        QCOMPARE(w.document()->undoStack()->count(), 1);
        // Drag the roll slider: the avatar follows while dragging (the trunk leans sideways
        // before the handle is let go); the whole drag is one undo step.
        QSlider* roll = panel->sliders(back)[0];
        roll->setSliderDown(true);
        for (int v : {20, 60, 100, 150}) {
            roll->setValue(v); // tenths of a degree
            QTest::qWait(20);
        }
        while (!w.poseWorkspace()->isPoseSettled() || w.poseWorkspace()->pose() == nullptr) {
            QVERIFY(settled.wait(30000));
        }
        QTest::qWait(100);
        while (!w.poseWorkspace()->isPoseSettled()) {
            QVERIFY(settled.wait(30000));
        }
        QVERIFY(roll->isSliderDown());
        const Eigen::Vector3d dragging = w.sceneView()->avatar()->segmentOrigin(Segment::Head);
        QVERIFY2((dragging - leaned).norm() > 0.01,
                 qPrintable(QString::number((dragging - leaned).norm())));
        roll->setSliderDown(false);
        QCOMPARE(w.document()->settings().corrections.at(back).rollDeg, 15.0);
        QCOMPARE(w.document()->undoStack()->count(), 2);
        // Ctrl+Z twice: back to the estimated mount and the avatar where it stood.
        w.sceneView()->setFocus();
        QTest::keyClick(w.sceneView(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(w.document()->settings().corrections.at(back).rollDeg, 0.0);
        QTest::keyClick(w.sceneView(), Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(w.document()->settings().corrections.empty());
        QCOMPARE(panel->spinBoxes(back)[1]->value(), 0.0);
        while (!w.poseWorkspace()->isPoseSettled()) {
            QVERIFY(settled.wait(30000));
        }
        QVERIFY((w.sceneView()->avatar()->segmentOrigin(Segment::Head) - neck).norm() < 1e-9);
        // Ctrl+Shift+Z redoes; Ctrl+S saves atomically into processing/mounting.json.
        QTest::keyClick(w.sceneView(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(w.document()->settings().corrections.at(back).pitchDeg, 10.0);
        QTest::keyClick(w.sceneView(), Qt::Key_S, Qt::ControlModifier);
        const auto file = MountingSettings::pathIn(dir.path().toStdString());
        QVERIFY(std::filesystem::exists(file));
        QCOMPARE(MountingSettings::load(file).corrections.at(back).pitchDeg, 10.0);
        QVERIFY(!w.windowTitle().endsWith(" *"));
        while (!w.poseWorkspace()->isPoseSettled()) {
            QVERIFY(settled.wait(30000));
        }
    }

    void demoVideosShowTheFrameForTheCursor()
    {
        MainWindow w;
        showDemo(w);
        if (QTest::currentTestFailed()) {
            return;
        }
        VideoPanel* panel = w.videoWorkspace()->panel();
        QCOMPARE(panel->cameraCount(), 2);
        QVERIFY(videosSettle(panel));
        const TimeNs origin = w.document()->processed()->sync->commonBeginTime();
        // Scrub to random times, forwards and back: each camera paints the frame whose interval
        // holds the cursor's session time, and its burned-in counter says so.
        std::mt19937 random(3);
        TimelineController* t = w.timeline();
        std::uniform_int_distribution<TimeNs> anyTime(t->range().begin, t->range().end - 1);
        for (int k = 0; k < 12; ++k) {
            const TimeNs at = anyTime(random);
            t->setCursor(at);
            QVERIFY(videosSettle(panel));
            for (int c = 0; c < 2; ++c) {
                const TimeNs videoTime = t->cursor() + origin - panel->offset(c);
                const auto expected =
                    static_cast<int>(std::floor(toSeconds(videoTime) * 30.0 + 1e-9));
                QCOMPARE(counterShown(panel->view(c)), expected);
                QVERIFY(panel->view(c)->caption().contains(QString("frame %1").arg(expected)));
            }
        }
        // Side by side by default; stacked puts the side camera under the front one.
        QVERIFY(panel->view(1)->mapTo(panel, QPoint()).x() >
                panel->view(0)->mapTo(panel, QPoint()).x());
        panel->findChild<QComboBox*>("videoLayout")->setCurrentIndex(1);
        QTest::qWait(50);
        QVERIFY(panel->view(1)->mapTo(panel, QPoint()).y() >
                panel->view(0)->mapTo(panel, QPoint()).y());
        // Playing moves the pictures on with the cursor.
        t->setCursor(t->range().begin + 60 * kNanosPerSecond);
        QVERIFY(videosSettle(panel));
        const int before = counterShown(panel->view(0));
        t->play();
        QTest::qWait(700);
        t->pause();
        QVERIFY(videosSettle(panel));
        QVERIFY2(counterShown(panel->view(0)) > before + 5,
                 qPrintable(QString::number(counterShown(panel->view(0)) - before)));
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            w.screenshot().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") + "/videos.png");
        }
    }

    void videoOffsetIsNudgedAlignedUndoneAndSaved()
    {
        QTemporaryDir dir;
        std::filesystem::copy(qEnvironmentVariable("INERTIALAB_DEMO").toStdString(),
                              dir.path().toStdString(), std::filesystem::copy_options::recursive);
        std::filesystem::remove_all(dir.path().toStdString() + "/processing");
        MainWindow w;
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        openAndWaitForPose(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        VideoPanel* panel = w.videoWorkspace()->panel();
        QCOMPARE(panel->cameraCount(), 2);
        QVERIFY(videosSettle(panel));
        const TimeNs trueOffset = panel->offset(0);
        TimelineController* t = w.timeline();
        t->setCursor(t->range().begin + 40 * kNanosPerSecond);
        QVERIFY(videosSettle(panel));
        const int shown = counterShown(panel->view(0));
        // +1 frame: the cursor shows the video's next frame (issue 21: it showed the one
        // before).
        QTest::mouseClick(panel->findChild<QToolButton*>("videoNudgeAhead_front"), Qt::LeftButton);
        QVERIFY(videosSettle(panel));
        QCOMPARE(counterShown(panel->view(0)), shown + 1);
        QVERIFY(w.windowTitle().endsWith(" *"));
        w.document()->undoStack()->undo();
        QVERIFY(videosSettle(panel));
        QCOMPARE(panel->offset(0), trueOffset);
        QCOMPARE(counterShown(panel->view(0)), shown);

        // A camera whose offset nobody knew: typed as starting with the timeline (0:00, the
        // same origin as the timeline's clock and the plots' axis).
        auto* box = panel->findChild<QDoubleSpinBox*>("videoOffset_front");
        box->setValue(0.0);
        QCOMPARE(panel->offset(0), w.document()->processed()->sync->commonBeginTime());
        // Scrub until the video shows the first movement (found here by looking at the
        // pictures, as a person would), then align it on the data's first motion start.
        VideoReader reader(dir.filePath("videos/front.mp4").toStdString());
        const auto moved = VideoMotionOnset::find(reader);
        QVERIFY(moved);
        const TimeNs origin = w.document()->processed()->sync->commonBeginTime();
        t->setCursor(reader.frameTimes()[*moved] + panel->offset(0) - origin + kNanosPerMilli);
        QVERIFY(videosSettle(panel));
        QCOMPARE(panel->shownFrame(0), std::optional<std::size_t>(*moved));
        auto* align = panel->findChild<QToolButton*>("videoAlign_front");
        QVERIFY(align && align->menu() && !align->menu()->actions().isEmpty());
        QAction* first = align->menu()->actions().front();
        QVERIFY(first->text().contains("the first"));
        first->trigger();
        const double errorFrames = toSeconds(panel->offset(0) - trueOffset) * 30.0;
        QVERIFY2(std::abs(errorFrames) <= 1.0, qPrintable(QString::number(errorFrames)));
        // Shown to the ms, on the timeline's time.
        QVERIFY(std::abs(box->value() - toSeconds(panel->offset(0) - origin)) <= 0.0005);
        // Ctrl+S keeps it in processing/video-sync.json; opening the session again restores it.
        const TimeNs aligned = panel->offset(0);
        QVERIFY(w.saveSettings());
        const auto file = VideoSyncSettings::pathIn(dir.path().toStdString());
        QCOMPARE(VideoSyncSettings::load(file).offsets.at("videos/front.mp4"), aligned);
        MainWindow again;
        openAndWaitForPose(again, dir.path());
        QCOMPARE(again.videoWorkspace()->panel()->offset(0), aligned);
        QCOMPARE(again.videoWorkspace()->panel()->offset(1), panel->offset(1));

        // A camera started 30 s after the timeline: before that it says so (and stays settled,
        // with nothing decoding on its own), then shows its first frames.
        box->setValue(30.0);
        t->setCursor(t->range().begin + 5 * kNanosPerSecond);
        QVERIFY(videosSettle(panel));
        QVERIFY2(panel->view(0)->message().contains("starts 25.000 s later"),
                 qPrintable(panel->view(0)->message()));
        QTest::qWait(200);
        QVERIFY(panel->view(0)->image().isNull());
        QVERIFY(panel->isSettled());
        t->setCursor(t->range().begin + 31 * kNanosPerSecond);
        QVERIFY(videosSettle(panel));
        QCOMPARE(counterShown(panel->view(0)), 30);
    }

    void badVideosSayWhyAndTheRestWorks()
    {
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        nlohmann::json manifest = test::TestSessionWriter::write(folder, 3, 12.0);
        std::filesystem::create_directories(folder / "videos");
        std::ofstream(folder / "videos" / "empty.mp4").close();
        {
            // An MP4 cut in half: its index (written last) is gone.
            const std::string demo =
                qEnvironmentVariable("INERTIALAB_DEMO").toStdString() + "/videos/side.mp4";
            std::ifstream in(demo, std::ios::binary);
            std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
            std::ofstream(folder / "videos" / "half.mp4", std::ios::binary)
                .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
        }
        manifest["videos"] = nlohmann::json::array(
            {{{"view", "front"}, {"file", "videos/missing.mp4"}, {"offset_ns", 0}},
             {{"view", "side"}, {"file", "videos/empty.mp4"}, {"offset_ns", 0}},
             {{"view", "top"}, {"file", "videos/half.mp4"}, {"offset_ns", 0}}});
        test::TestSessionWriter::writeManifest(folder, manifest);
        MainWindow w;
        w.show();
        openAndWaitForPose(w, dir.path());
        if (QTest::currentTestFailed()) {
            return;
        }
        VideoPanel* panel = w.videoWorkspace()->panel();
        QCOMPARE(panel->cameraCount(), 3);
        QVERIFY(videosSettle(panel));
        QVERIFY2(panel->view(0)->message().contains("missing.mp4") &&
                     panel->view(0)->message().contains("does not exist"),
                 qPrintable(panel->view(0)->message()));
        QVERIFY(panel->view(1)->message().contains("empty (0 bytes)"));
        QVERIFY2(panel->view(2)->message().contains("half.mp4"),
                 qPrintable(panel->view(2)->message()));
        // The rest of the window works: the nodes are listed and the timeline scrubs.
        QCOMPARE(w.nodeTable()->rowCount(), 3);
        w.timeline()->setCursor(w.timeline()->range().begin + 5 * kNanosPerSecond);
        QVERIFY(std::abs(w.poseWorkspace()->signalPlot()->cursorSeconds() -
                         toSeconds(w.timeline()->range().begin + 5 * kNanosPerSecond)) < 1e-6);
    }

    void demoSessionIsSynchronizedAndItsReportShown()
    {
        MainWindow w;
        w.show();
        QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
        w.openSession(qEnvironmentVariable("INERTIALAB_DEMO"));
        QVERIFY(loaded.wait(60000));
        const SessionDocument* doc = w.document()->processed().get();
        QVERIFY2(doc->sync.has_value(), doc->syncError.c_str());
        // Every node on one time base: same samples, same times.
        for (std::size_t i = 0; i < doc->nodeCount(); ++i) {
            QCOMPARE(doc->stream(i).size(), doc->stream(0).size());
            QCOMPARE(doc->stream(i).time.front(), doc->range.begin);
        }
        // View > Synchronization report lists the ten nodes.
        QAction* action = w.findChild<QAction*>("actionSyncReport");
        QVERIFY(action);
        action->trigger();
        QVERIFY(w.syncReportDialog() && w.syncReportDialog()->isVisible());
        QTableWidget* table = w.syncReportDialog()->nodeTable();
        QCOMPARE(table->rowCount(), 10);
        int references = 0;
        for (int row = 0; row < 10; ++row) {
            references += table->item(row, 2)->text() == "reference" ? 1 : 0;
        }
        QCOMPARE(references, 1);
        // What the confidence means is said, and warnings wrap instead of being cut off.
        QVERIFY(table->horizontalHeaderItem(6)->toolTip().contains("1 - 0.5^k"));
        QVERIFY(table->wordWrap());
        // For a person to look at: INERTIALAB_TEST_SHOTS=DIR keeps a picture of the report.
        const QImage shot = w.syncReportDialog()->grab().toImage();
        QVERIFY(!shot.isNull());
        if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
            shot.save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") + "/sync-report.png");
        }
    }

    void badSessionShowsErrorAndWindowKeepsWorking()
    {
        QTemporaryDir bad;
        test::TestSessionWriter::write(bad.path().toStdString(), 2, 4.0);
        QFile::remove(bad.filePath("nodes/node2.csv"));
        MainWindow w;
        w.show();
        QSignalSpy failed(&w, &MainWindow::sessionFailed);
        w.openSession(bad.path());
        QVERIFY(failed.wait(20000));
        QVERIFY(w.lastError().contains("node2.csv"));
        QVERIFY(w.lastError().contains("does not exist"));
        auto* box = w.findChild<QMessageBox*>("sessionErrorBox");
        QVERIFY(box != nullptr);
        QVERIFY(box->informativeText().contains("node 2 (right upper arm)"));
        box->close();

        QTemporaryDir good;
        test::TestSessionWriter::write(good.path().toStdString(), 2, 4.0);
        QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
        w.openSession(good.path());
        QVERIFY(loaded.wait(20000));
        QCOMPARE(w.nodeTable()->rowCount(), 2);
    }

    void closingWhileLoadingIsSafe()
    {
        // The loader's worker reports progress through the window's objects: closing the
        // window mid-load must wait for it, not leave it writing to freed memory (asan run).
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.path().toStdString(), 10, 300.0);
        auto* w = new MainWindow;
        w->show();
        QSignalSpy loaded(w, &MainWindow::sessionLoaded);
        w->openSession(dir.path());
        delete w;
        QTest::qWait(200);
        QCOMPARE(loaded.count(), 0);
    }

    void screenshotCommandWritesPng()
    {
        QTemporaryDir dir;
        test::TestSessionWriter::write(dir.filePath("session").toStdString(), 2, 6.0);
        const QString png = dir.filePath("shot.png");
        QProcess p;
        p.start(qEnvironmentVariable("INERTIALAB_GUI"),
                {"--screenshot", png, dir.filePath("session")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QImage image(png);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), QSize(1600, 1000));
        QVERIFY(distinctColours(image) > 8);
    }

    void benchScrubPrintsRedrawTimes()
    {
        // The measurement itself is reported in the issue, not asserted (a busy machine would
        // flake); this checks that the command runs and says what it measured.
        QProcess p;
        p.start(qEnvironmentVariable("INERTIALAB_GUI"),
                {"--bench-scrub", "--bench-steps", "20", qEnvironmentVariable("INERTIALAB_DEMO")});
        QVERIFY(p.waitForFinished(120000));
        QCOMPARE(p.exitCode(), 0);
        const QJsonObject out = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
        for (const char* key :
             {"open_ms", "p50_ms", "p95_ms", "max_ms", "scene_p95_ms", "plots_p95_ms"}) {
            QVERIFY2(out.value(key).toDouble() > 0.0, key);
        }
        QCOMPARE(out.value("steps").toInt(), 20);
        QVERIFY(out.value("frames").toInt() > 4000);
    }

    void helpAndVersionNeedNoDisplay()
    {
        // Issue 22: without a display, --help aborted (exit 134) and a plain start did too.
        QProcessEnvironment headless = QProcessEnvironment::systemEnvironment();
        for (const char* v : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM", "XAUTHORITY"}) {
            headless.remove(v);
        }
        auto run = [&](const QStringList& args) {
            QProcess p;
            p.setProcessEnvironment(headless);
            p.start(qEnvironmentVariable("INERTIALAB_GUI"), args);
            p.waitForFinished(60000);
            return std::tuple{p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
                              QString::fromUtf8(p.readAllStandardOutput()),
                              QString::fromUtf8(p.readAllStandardError())};
        };
        const auto [helpCode, help, helpErr] = run({"--help"});
        QCOMPARE(helpCode, 0);
        QVERIFY2(help.contains("--screenshot") && help.contains("--bench-scrub"),
                 qPrintable(help + helpErr));
        const auto [versionCode, version, versionErr] = run({"--version"});
        QCOMPARE(versionCode, 0);
        QVERIFY2(version.contains(INERTIALAB_VERSION), qPrintable(version + versionErr));
        const auto [startCode, startOut, start] = run({"--empty"});
        QCOMPARE(startCode, 1);
        QVERIFY2(start.startsWith("error: ") && start.contains("needs a display"),
                 qPrintable(start));
    }

    void startsOnTheDemoSession()
    {
        QTemporaryDir dir;
        const QString png = dir.filePath("demo.png");
        QProcess p;
        p.start(qEnvironmentVariable("INERTIALAB_GUI"), {"--screenshot", png});
        QVERIFY(p.waitForFinished(60000));
        // Exit code 0: the session opened (a failed one exits 1); the title names it.
        QCOMPARE(p.exitCode(), 0);
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(out.contains("InertiaLab - ") && out.contains("demo-session"), qPrintable(out));
        QVERIFY(!QImage(png).isNull());
    }
};

INERTIALAB_GUI_TEST_MAIN(TstMainWindow)
#include "tst_main_window.moc"
