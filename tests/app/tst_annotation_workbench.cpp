// The workbench's annotating, driven as a user would: keys, mouse drags on the track, the
// panels' buttons and the edit dialog, on a simulated session whose near-falls are known.
#include "app/AnnotationController.h"
#include "app/AnnotationWorkspace.h"
#include "app/ClipExportDialog.h"
#include "app/MainWindow.h"
#include "app/PoseWorkspace.h"
#include "app/WorkbenchDocument.h"
#include "core/analysis/SessionNearFalls.h"
#include "core/annotate/AnnotationFile.h"
#include "core/annotate/AnnotationImport.h"
#include "core/annotate/AnnotationProposals.h"
#include "core/body/MountingSettings.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/pipeline/ProcessingSettings.h"
#include "core/session/Session.h"
#include "core/simulate/SessionSimulator.h"
#include "core/sync/SessionSynchronizer.h"
#include "core/video/ClipMargins.h"
#include "core/video/VideoReader.h"
#include "tests/support/GuiTestMain.h"
#include "tests/support/TestMount.h"
#include "widgets/AnnotationEditDialog.h"
#include "widgets/AnnotationPanel.h"
#include "widgets/AnnotationTrack.h"
#include "widgets/MountingPanel.h"
#include "widgets/NearFallReviewPanel.h"
#include "widgets/SceneGlWindow.h"
#include "widgets/TimelineController.h"
#include "widgets/VtkSceneWidget.h"

#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <unistd.h>

using namespace inertialab;

namespace {

/// Shows the window (1400 x 900, active, so that its keys work) and opens the session in it.
void showAndOpen(MainWindow& w, const QString& folder)
{
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QSignalSpy loaded(&w, &MainWindow::sessionLoaded);
    w.openSession(folder);
    QVERIFY(loaded.wait(60000));
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
}

/// Presses, drags in steps and releases the left button on the track.
void drag(AnnotationTrack* track, QPoint from, QPoint to)
{
    QTest::mousePress(track, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 5; ++i) {
        QTest::mouseMove(track, from + (to - from) * i / 5);
    }
    QTest::mouseRelease(track, Qt::LeftButton, {}, to);
}

TimeNs seconds(double s)
{
    return static_cast<TimeNs>(std::llround(s * 1e9));
}

} // namespace

class TstAnnotationWorkbench : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString session_; ///< ADL 1 with 3 simulated near-falls and a fall

    /// A fresh copy of the simulated session (each test edits its own).
    QString copy(const QString& name)
    {
        const std::filesystem::path to = dir_.filePath(name).toStdString();
        std::filesystem::copy(session_.toStdString(), to, std::filesystem::copy_options::recursive);
        return QString::fromStdString(to.string());
    }

    /// A workbench with the session open, or null (the test has failed).
    static std::unique_ptr<MainWindow> openWindow(const QString& folder)
    {
        auto w = std::make_unique<MainWindow>();
        showAndOpen(*w, folder);
        return QTest::currentTestFailed() ? nullptr : std::move(w);
    }

    static AnnotationController* controller(MainWindow& w) { return w.annotations()->controller(); }

    /// Opens the edit dialog on the annotation, as a double-click does, and lets answer fill it
    /// in once it is up; false when no dialog came within 10 s (instead of hanging the test).
    static bool editAnswering(MainWindow& w, const std::string& id,
                              const std::function<void(AnnotationEditDialog*)>& answer)
    {
        bool sawDialog = false;
        QObject guard; // its timers end with the edit
        std::function<void(int)> look;
        look = [&](int tries) {
            AnnotationEditDialog* d = nullptr;
            for (QWidget* top : QApplication::topLevelWidgets()) {
                if (auto* found = qobject_cast<AnnotationEditDialog*>(top);
                    found != nullptr && found->isVisible()) {
                    d = found;
                }
            }
            if (d == nullptr) {
                if (tries < 100) {
                    QTimer::singleShot(100, &guard, [&look, tries] { look(tries + 1); });
                }
                return;
            }
            sawDialog = true;
            answer(d);
        };
        QTimer::singleShot(100, &guard, [&look] { look(0); });
        w.annotations()->edit(QString::fromStdString(id));
        return sawDialog;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName("InertiaLabTests");
        SimulationOptions o;
        o.adl = 1;
        o.seed = 4;
        o.nearFalls = 3;
        o.falls = 1;
        session_ = dir_.filePath("adl1-nf3-f1");
        SessionSimulator(o).write(session_.toStdString());
    }

    void markInAndOutAnnotateAndUndo()
    {
        const QString folder = copy("inout");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        TimelineController* t = w->timeline();
        QWidget* focus = w->sceneView();
        focus->setFocus();
        t->setCursor(t->range().begin + seconds(2.0));
        QTest::keyClick(focus, Qt::Key_I);
        QCOMPARE(*c->markIn(), t->range().begin + seconds(2.0));
        t->setCursor(t->range().begin + seconds(4.5));
        QTest::keyClick(focus, Qt::Key_O);
        QCOMPARE(c->set().annotations().size(), std::size_t(1));
        const Annotation a = c->set().annotations().front();
        QCOMPARE(a.begin, t->range().begin + seconds(2.0));
        QCOMPARE(a.end, t->range().begin + seconds(4.5));
        QCOMPARE(a.tier, std::string("ADL"));
        QCOMPARE(a.label, std::string("ADL 1"));
        QVERIFY(!a.author.empty());
        QVERIFY(!a.created.empty());
        QVERIFY(!c->markIn().has_value());
        QVERIFY(!w->annotations()->track()->barOf(a.id).isEmpty());
        QCOMPARE(w->annotations()->panel()->table()->rowCount(), 1);
        // Annotations save themselves: the window has nothing unsaved.
        QVERIFY(!w->windowTitle().endsWith('*'));

        // O without an in point: an instant.
        t->setCursor(t->range().begin + seconds(6.0));
        QTest::keyClick(focus, Qt::Key_O);
        QCOMPARE(c->set().annotations().size(), std::size_t(2));
        QVERIFY(c->set().annotations().back().isInstant());

        QTest::keyClick(focus, Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(focus, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(c->set().empty());
        QCOMPARE(w->annotations()->panel()->table()->rowCount(), 0);
        QTest::keyClick(focus, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(c->set().annotations().size(), std::size_t(1));
        QCOMPARE(c->set().annotations().front(), a); // the same id, times and stamps

        // Delete removes the selected one; Escape clears the selection first, then nothing.
        c->select(a.id);
        QTest::keyClick(focus, Qt::Key_Delete);
        QVERIFY(c->set().empty());
        QTest::keyClick(focus, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(c->set().annotations().size(), std::size_t(1));
        c->select(a.id);
        QTest::keyClick(focus, Qt::Key_Escape);
        QVERIFY(c->selected().empty());
        QTest::keyClick(focus, Qt::Key_Delete);
        QCOMPARE(c->set().annotations().size(), std::size_t(1));
    }

    void tierNamesStayReadableOverBars()
    {
        // Issue 21: a bar under the row's right end hid the tier's name.
        const QString folder = copy("tier-names");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        AnnotationTrack* track = w->annotations()->track();
        const std::optional<std::string> id = c->create("ADL", track->view()); // the whole row
        QVERIFY(id);
        QVERIFY(!track->barOf(*id).isEmpty());
        const QRect chip = track->tierNameRect(0);
        QVERIFY(!chip.isEmpty());
        QVERIFY(track->barOf(*id).intersects(chip));
        QVERIFY(track->tierNameRect(1).isEmpty());
        const QImage shot = track->grab().toImage();
        const QColor bar = AnnotationTrack::colorOf(c->set().find(*id)->label);
        int barColoured = 0;
        int all = 0;
        for (int y = chip.top() + 1; y < chip.bottom(); ++y) {
            for (int x = chip.left() + 1; x < chip.right(); ++x) {
                const QColor px = shot.pixelColor(x, y);
                barColoured += std::abs(px.red() - bar.red()) + std::abs(px.green() - bar.green()) +
                                   std::abs(px.blue() - bar.blue()) <
                               30;
                ++all;
            }
        }
        QVERIFY(all > 0);
        QVERIFY2(barColoured < all / 5,
                 qPrintable(QString("%1 of %2 px are the bar's colour").arg(barColoured).arg(all)));
        if (const QByteArray dir = qgetenv("INERTIALAB_TEST_SHOTS"); !dir.isEmpty()) {
            shot.save(QString::fromLocal8Bit(dir) + "/tier-names.png");
        }
    }

    void dragToCreateMoveAndResize()
    {
        const QString folder = copy("drag");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        AnnotationTrack* track = w->annotations()->track();
        QVERIFY(track->width() > 300);
        QCOMPARE(track->rows(), std::vector<std::string>{"ADL"}); // the current tier's row
        const int y = AnnotationTrack::kRowHeight / 2;

        drag(track, QPoint(100, y), QPoint(220, y));
        QCOMPARE(c->set().annotations().size(), std::size_t(1));
        Annotation a = c->set().annotations().front();
        // On the samples nearest to where the mouse went (issue 21: they were not snapped).
        TimelineController* t = w->timeline();
        QCOMPARE(a.begin, t->onGrid(track->timeAt(100)));
        QCOMPARE(a.end, t->onGrid(track->timeAt(220)));
        QCOMPARE((a.begin - t->range().begin) % t->frame(), TimeNs{0});
        QCOMPARE((a.end - t->range().begin) % t->frame(), TimeNs{0});
        QVERIFY(std::abs(a.begin - track->timeAt(100)) <= t->frame() / 2);
        QCOMPARE(c->selected(), a.id);

        // Move by the middle: both ends go 50 px later, to the nearest sample.
        drag(track, QPoint(160, y), QPoint(210, y));
        const Annotation moved = *c->set().find(a.id);
        QCOMPARE(moved.begin, t->onGrid(a.begin + track->timeAt(210) - track->timeAt(160)));
        QCOMPARE(moved.end - moved.begin, a.end - a.begin);

        // Resize by the end edge.
        const QRect bar = track->barOf(a.id);
        drag(track, QPoint(bar.right(), y), QPoint(bar.right() + 40, y));
        const Annotation resized = *c->set().find(a.id);
        QCOMPARE(resized.begin, moved.begin);
        QVERIFY(resized.end > moved.end);
        QCOMPARE((resized.end - t->range().begin) % t->frame(), TimeNs{0});

        // A click on an empty place seeks there and selects nothing.
        QTest::mouseClick(track, Qt::LeftButton, {}, QPoint(30, y));
        QVERIFY(c->selected().empty());
        QCOMPARE(w->timeline()->cursor(), track->timeAt(30));

        // Three steps back: nothing; three forward: as resized.
        w->document()->undoStack()->undo();
        QCOMPARE(*c->set().find(a.id), moved);
        w->document()->undoStack()->undo();
        w->document()->undoStack()->undo();
        QVERIFY(c->set().empty());
        w->document()->undoStack()->redo();
        w->document()->undoStack()->redo();
        w->document()->undoStack()->redo();
        QCOMPARE(*c->set().find(a.id), resized);
    }

    void autosavedWithinTwoSecondsAndRestored()
    {
        const QString folder = copy("autosave");
        const std::filesystem::path file = AnnotationFile::pathIn(folder.toStdString());
        AnnotationSet made;
        {
            const auto w = openWindow(folder);
            QVERIFY(w);
            AnnotationController* c = controller(*w);
            QVERIFY(!std::filesystem::exists(file)); // opening writes nothing
            c->setCurrentLabel("loss of balance");
            QVERIFY(c->create("reviewer B", {seconds(1.25), seconds(3.000000007)}).has_value());
            QElapsedTimer clock;
            clock.start();
            QTRY_VERIFY_WITH_TIMEOUT(std::filesystem::exists(file) && !c->hasPendingSave(), 2000);
            QVERIFY(clock.elapsed() < 2000);
            QCOMPARE(AnnotationFile::load(file), c->set());
            // An edit made just before closing is not lost either.
            QVERIFY(c->create("reviewer B", {seconds(5.0), seconds(5.0)}).has_value());
            made = c->set();
        }
        MainWindow again;
        showAndOpen(again, folder);
        QCOMPARE(controller(again)->set(), made);
        QCOMPARE(controller(again)->set().annotations().front().end, seconds(3.000000007));
    }

    void aReadOnlySessionOpensAndSaysItCannotSave()
    {
        // Issue 22: a session on a read-only disk (a DVD, a share mounted read-only) is
        // reviewed as any other; an edit that cannot be saved says so where one looks, and
        // closing puts the annotations where they can be written, named in the message.
        const QString folder = copy("read-only");
        const std::filesystem::path view = dir_.filePath("read-only-view").toStdString();
        std::filesystem::create_directory(view);
        QString why;
        std::unique_ptr<test::TestMount> mount;
        if (::geteuid() == 0) {
            mount = test::TestMount::readOnlyView(folder.toStdString(), view, why);
            if (!mount) {
                QSKIP(qPrintable("root, but " + why));
            }
        } else {
            QSKIP("needs root for a read-only bind mount (tst_faults covers permission bits)");
        }
        std::filesystem::path recovery;
        {
            const auto w = openWindow(QString::fromStdString(view.string()));
            QVERIFY(w);
            AnnotationController* c = controller(*w);
            QVERIFY(c->create("reviewer C", {seconds(2.0), seconds(3.0)}).has_value());
            AnnotationPanel* panel = w->findChild<AnnotationPanel*>();
            QVERIFY(panel);
            QTRY_VERIFY_WITH_TIMEOUT(panel->status()->text().contains("not saved"), 5000);
            QVERIFY2(panel->status()->text().contains("Read-only file system"),
                     qPrintable(panel->status()->text()));
            if (const QByteArray shots = qgetenv("INERTIALAB_TEST_SHOTS"); !shots.isEmpty()) {
                w->grab().save(QString::fromLocal8Bit(shots) + "/read-only-session.png");
            }
            // Closing asks, saying why and where the copy is; "close, keeping the copy".
            QString asked;
            QObject guard;
            std::function<void(int)> answer = [&](int tries) {
                auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
                if (box == nullptr || box->objectName() != "annotationsNotSavedBox") {
                    if (tries < 100) {
                        QTimer::singleShot(100, &guard, [&answer, tries] { answer(tries + 1); });
                    }
                    return;
                }
                asked = box->text();
                box->button(QMessageBox::Discard)->click();
            };
            QTimer::singleShot(100, &guard, [&answer] { answer(0); });
            w->close();
            QVERIFY2(asked.contains("Read-only file system") &&
                         asked.contains("A copy of them is in"),
                     qPrintable(asked));
            recovery = c->recoveryFile();
            QVERIFY2(asked.contains(QString::fromStdString(recovery.string())), qPrintable(asked));
        }
        QVERIFY(!recovery.empty());
        QVERIFY(std::filesystem::exists(recovery));
        QCOMPARE(AnnotationFile::load(recovery).annotations().size(), std::size_t(1));
        std::filesystem::remove(recovery);
        QVERIFY(!std::filesystem::exists(AnnotationFile::pathIn(folder.toStdString())));
    }

    void editDialogChangesTierLabelAndText()
    {
        const QString folder = copy("dialog");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        const std::string id = *c->create("ADL", {seconds(2.0), seconds(3.0)});
        const TimeNs end = c->set().find(id)->end;
        // Issue 21: the vocabulary's descriptions were only in the combo's tooltips.
        const AnnotationVocabulary& words = c->set().vocabulary();
        const QLabel* meaning = w->annotations()->panel()->labelDescription();
        QVERIFY(!words.descriptionOf("ADL 1").empty());
        for (QDockWidget* dock : w->findChildren<QDockWidget*>()) {
            if (dock->isAncestorOf(w->annotations()->panel())) {
                dock->raise(); // its tab in front
            }
        }
        QTRY_VERIFY(meaning->isVisible());
        QVERIFY2(meaning->width() > 200, qPrintable(QString::number(meaning->width())));
        QVERIFY(meaning->text().contains(QString::fromStdString(words.descriptionOf("ADL 1"))));
        c->setCurrentLabel(AnnotationVocabulary::kNearFall);
        QVERIFY(meaning->text().contains(
            QString::fromStdString(words.descriptionOf(AnnotationVocabulary::kNearFall))));
        if (const QByteArray dir = qgetenv("INERTIALAB_TEST_SHOTS"); !dir.isEmpty()) {
            w->annotations()->panel()->grab().save(QString::fromLocal8Bit(dir) +
                                                   "/label-description.png");
        }
        c->setCurrentLabel("ADL 1");
        const bool sawDialog = editAnswering(*w, id, [&](AnnotationEditDialog* d) {
            if (const QByteArray dir = qgetenv("INERTIALAB_TEST_SHOTS"); !dir.isEmpty()) {
                d->grab().save(QString::fromLocal8Bit(dir) + "/edit-dialog.png");
            }
            QCOMPARE(d->labelDescription()->text(),
                     QString::fromStdString(words.descriptionOf("ADL 1")));
            d->tierChoice()->setCurrentText("reviewer A");
            d->labelChoice()->setCurrentText("artefact");
            QCOMPARE(d->labelDescription()->text(),
                     QString::fromStdString(words.descriptionOf("artefact")));
            d->beginBox()->setValue(1.5);
            d->textEdit()->setPlainText("strap slipped, \"re-taped\"");
            d->accept();
        });
        QVERIFY(sawDialog);
        const Annotation* a = c->set().find(id);
        QVERIFY(a != nullptr);
        QCOMPARE(a->tier, std::string("reviewer A"));
        QCOMPARE(a->label, std::string("artefact"));
        QCOMPARE(a->begin, seconds(1.5));
        QCOMPARE(a->end, end); // not touched: kept to the ns
        QCOMPARE(a->text, std::string("strap slipped, \"re-taped\""));
        QCOMPARE(w->annotations()->track()->rows().front(), std::string("ADL"));
        w->document()->undoStack()->undo();
        QCOMPARE(c->set().find(id)->label, std::string("ADL 1"));
    }

    void exportsTheAnnotationsFromThePanel()
    {
        // Issue 21: annotations leave the window as the CLI writes them (ELAN, CSV, JSON).
        const QString folder = copy("export");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        const TimeRange all = w->timeline()->range();
        c->create("ADL", {all.begin + seconds(2.0), all.begin + seconds(3.5)});
        c->create("notes", {all.begin + seconds(5.0), all.begin + seconds(5.0)});
        QVERIFY(w->annotations()->panel()->findChild<QToolButton*>("annotationExportFile"));
        for (const QString& name : {QString("out.eaf"), QString("out.csv"), QString("out.json")}) {
            const QString file = dir_.filePath(name);
            QVERIFY2(w->annotations()->exportTo(file), qPrintable(name));
            AnnotationSet back;
            AnnotationImport::read(file.toStdString(), back);
            QCOMPARE(back.annotations().size(), std::size_t(2));
            for (const Annotation& a : c->set().annotations()) {
                bool found = false;
                for (const Annotation& b : back.annotations()) {
                    found = found || (b.tier == a.tier && std::abs(b.begin - a.begin) < 1000000 &&
                                      std::abs(b.end - a.end) < 1000000); // ELAN keeps ms
                }
                QVERIFY2(found, qPrintable(name + ": " + QString::fromStdString(a.id)));
            }
        }
        // Another extension: a sentence in the panel, nothing written.
        QVERIFY(!w->annotations()->exportTo(dir_.filePath("out.txt")));
        QVERIFY2(
            w->annotations()->panel()->status()->text().contains(".eaf (ELAN), .csv and .json"),
            qPrintable(w->annotations()->panel()->status()->text()));
        QVERIFY(!QFile::exists(dir_.filePath("out.txt")));
    }

    void editDialogNeverChangesOneFieldWhileTheOtherIsTyped()
    {
        // Issue 21: typing "60" into End of a 48.587-56.625 s annotation used to clamp Begin
        // down to 6 at the first keystroke, and OK saved 6-60 s.
        const QString folder = copy("typing");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        const TimeRange all = w->timeline()->range();
        const TimeNs begin = all.begin + seconds(48.587);
        const std::string id = *c->create("ADL", {begin, all.begin + seconds(56.625)});
        const TimeNs stored = c->set().find(id)->begin;
        QString refused;
        bool closedOnBadRange = true;
        QList<double> beginsSeen; // after the early end, after the meant one, as first shown
        const bool sawDialog = editAnswering(*w, id, [&](AnnotationEditDialog* d) {
            const double shownBegin = d->beginBox()->value();
            auto type = [d](const QString& text) {
                auto* edit = d->endBox()->findChild<QLineEdit*>();
                edit->selectAll();
                QTest::keyClicks(edit, text);
                QTest::keyClick(edit, Qt::Key_Tab); // leaves the field: the value is taken
            };
            // Too early an end: the begin stays, and OK says why and stays open.
            type(QString::number(toSeconds(all.begin) + 6.0, 'f', 3));
            beginsSeen << d->beginBox()->value();
            d->accept();
            closedOnBadRange = !d->isVisible();
            refused = d->problemLabel()->text();
            if (!qEnvironmentVariable("INERTIALAB_TEST_SHOTS").isEmpty()) {
                d->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") +
                               "/annotation-edit-refused.png");
            }
            // The end the user meant.
            type(QString::number(toSeconds(all.begin) + 60.0, 'f', 3));
            beginsSeen << d->beginBox()->value();
            beginsSeen << shownBegin;
            d->accept(); // (no check in here: a failed one would leave the dialog up)
            if (d->isVisible()) {
                d->reject(); // refused: the comparisons below say why
            }
        });
        QVERIFY(sawDialog);
        QCOMPARE(beginsSeen.size(), 3);
        QCOMPARE(beginsSeen[0], beginsSeen[2]);
        QCOMPARE(beginsSeen[1], beginsSeen[2]);
        QVERIFY(!closedOnBadRange);
        QVERIFY2(refused.contains("before the begin"), qPrintable(refused));
        const Annotation* a = c->set().find(id);
        QVERIFY(a != nullptr);
        QCOMPARE(a->begin, stored); // untouched: kept to the ns
        QVERIFY(std::abs(toSeconds(a->end - all.begin) - 60.0) < 1e-3);
    }

    void editDialogRefusesTimesOutsideTheSession()
    {
        const QString folder = copy("outside");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        const TimeRange all = w->timeline()->range();
        const std::string id =
            *c->create("ADL", {all.begin + seconds(2.0), all.begin + seconds(3.0)});
        const Annotation before = *c->set().find(id);
        QStringList said;
        const bool sawDialog = editAnswering(*w, id, [&](AnnotationEditDialog* d) {
            d->endBox()->setValue(toSeconds(all.end) + 100.0);
            said << d->problem();
            d->endBox()->setValue(toSeconds(all.begin) + 3.0);
            d->beginBox()->setValue(toSeconds(all.begin) - 5.0);
            said << d->problem();
            d->beginBox()->setValue(toSeconds(all.begin) + 2.0);
            d->tierChoice()->setCurrentText("  ");
            said << d->problem();
            d->reject();
        });
        QVERIFY(sawDialog);
        QCOMPARE(said.size(), 3);
        QVERIFY2(said[0].contains("after the session ends"), qPrintable(said[0]));
        QVERIFY2(said[1].contains("before the session starts"), qPrintable(said[1]));
        QVERIFY2(said[2].contains("tier needs a name"), qPrintable(said[2]));
        QCOMPARE(c->set().find(id)->end, before.end); // cancelled: nothing changed
    }

    void editOfAnAnnotationRemovedMeanwhileSaysSo()
    {
        const QString folder = copy("vanished");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        const std::string id = *c->create("ADL", {seconds(2.0), seconds(3.0)});
        const std::string other = *c->create("ADL", {seconds(5.0), seconds(6.0)});
        QSignalSpy said(c, &AnnotationController::message);
        // While the dialog is open a proposal replaces the tier (the annotation goes with it).
        const bool sawDialog = editAnswering(*w, id, [&](AnnotationEditDialog* d) {
            Annotation kept = *c->set().find(other);
            c->replaceTier("ADL", {kept}, QStringLiteral("Propose repetitions"));
            d->textEdit()->setPlainText("too late");
            d->accept();
        });
        QVERIFY(sawDialog);
        QVERIFY(c->set().find(id) == nullptr);
        QVERIFY(c->set().find(other) != nullptr);
        QCOMPARE(said.count(), 1);
        QVERIFY2(said.front().front().toString().contains("removed while you edited"),
                 qPrintable(said.front().front().toString()));
        QVERIFY(w->statusBar()->currentMessage().contains("not applied"));
    }

    void editDialogGoesWithItsSession()
    {
        // Both sessions get an annotation with the same id; the dialog open on the first one
        // must not write into the second when that is opened meanwhile.
        const QString second = copy("second");
        const QString first = copy("first");
        const auto w = openWindow(second);
        QVERIFY(w);
        const std::string idThere = *controller(*w)->create("ADL", {seconds(4.0), seconds(5.0)});
        QVERIFY(controller(*w)->saveNow());
        showAndOpen(*w, first);
        const std::string id = *controller(*w)->create("ADL", {seconds(2.0), seconds(3.0)});
        QCOMPARE(id, idThere);
        bool stillUp = true;
        const bool sawDialog = editAnswering(*w, id, [&](AnnotationEditDialog* d) {
            d->textEdit()->setPlainText("meant for the first session");
            QSignalSpy loaded(w.get(), &MainWindow::sessionLoaded);
            w->openSession(second);
            QVERIFY(loaded.wait(60000));
            stillUp = d->isVisible();
            d->accept();
        });
        QVERIFY(sawDialog);
        QVERIFY(!stillUp);
        const Annotation* there = controller(*w)->set().find(idThere);
        QVERIFY(there != nullptr);
        QCOMPARE(there->begin, seconds(4.0));
        QVERIFY(there->text.empty());
    }

    void nextPreviousAndFilter()
    {
        const QString folder = copy("jump");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        TimelineController* t = w->timeline();
        const std::string a = *c->create("ADL", {seconds(2.0), seconds(3.0)});
        const std::string b = *c->create("notes", {seconds(5.0), seconds(5.0)});
        const std::string d = *c->create("ADL", {seconds(8.0), seconds(9.0)});
        t->setCursor(t->range().begin);
        QWidget* focus = w->sceneView();
        focus->setFocus();
        QTest::keyClick(focus, Qt::Key_Right, Qt::AltModifier);
        QCOMPARE(t->cursor(), seconds(2.0));
        QCOMPARE(c->selected(), a);
        QTest::keyClick(focus, Qt::Key_Right, Qt::AltModifier);
        QCOMPARE(c->selected(), b);
        QTest::keyClick(focus, Qt::Key_Right, Qt::AltModifier);
        QCOMPARE(c->selected(), d);
        QTest::keyClick(focus, Qt::Key_Left, Qt::AltModifier);
        QCOMPARE(c->selected(), b);

        // Only the tier "ADL": the track has its row alone, the list two rows, and the jumps
        // skip the note.
        AnnotationPanel* panel = w->annotations()->panel();
        QAction* adl = nullptr;
        for (QAction* action : panel->tierFilterButton()->menu()->actions()) {
            if (action->text() == "ADL") {
                adl = action;
            }
        }
        QVERIFY(adl != nullptr);
        adl->setChecked(true);
        QCOMPARE(w->annotations()->track()->rows(), std::vector<std::string>{"ADL"});
        QCOMPARE(panel->table()->rowCount(), 2);
        QVERIFY(w->annotations()->track()->barOf(b).isEmpty());
        t->setCursor(t->range().begin);
        QTest::keyClick(focus, Qt::Key_Right, Qt::AltModifier);
        QTest::keyClick(focus, Qt::Key_Right, Qt::AltModifier);
        QCOMPARE(c->selected(), d);
        // Selecting in the list moves the cursor there.
        panel->table()->selectRow(0);
        QCOMPARE(c->selected(), a);
        QCOMPARE(t->cursor(), seconds(2.0));
    }

    void nearFallReviewAcceptsAndRejects()
    {
        const QString folder = copy("review");
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        NearFallReviewPanel* review = w->annotations()->review();
        QSignalSpy settled(w->annotations(), &AnnotationWorkspace::proposalsSettled);
        QTest::mouseClick(review->findButton(), Qt::LeftButton);
        QVERIFY(settled.wait(30000));
        // The simulator's three near-falls and its fall, each found as what it is, nothing else.
        const ProcessedSession processed = ProcessedSession::open(folder.toStdString());
        const SynchronizedSession& synced = processed.requireSynced();
        const std::vector<SessionNearFalls::TruthEvent> truth =
            SessionNearFalls::eventsIn(folder.toStdString(), synced);
        QCOMPARE(truth.size(), std::size_t(4));
        QCOMPARE(review->table()->rowCount(), 4);
        std::vector<std::string> ids;
        for (const Annotation& a : c->set().annotations()) {
            QCOMPARE(a.tier, std::string(AnnotationProposals::kNearFallTier));
            bool overlaps = false;
            for (const SessionNearFalls::TruthEvent& r : truth) {
                overlaps = overlaps || (a.begin <= r.range.end && r.range.begin <= a.end &&
                                        a.label == toKey(r.kind));
            }
            QVERIFY2(overlaps, a.id.c_str());
            ids.push_back(a.id);
        }
        QStringList kinds;
        for (int row = 0; row < review->table()->rowCount(); ++row) {
            kinds << review->table()->item(row, 1)->text();
        }
        QCOMPARE(kinds.count("fall"), 1);
        QCOMPARE(kinds.count("near-fall"), 3);
        QVERIFY(review->table()->item(0, 3)->text().toDouble() > 0.0); // the score
        QVERIFY(!review->table()->item(0, 4)->text().isEmpty());       // the reason

        review->table()->selectRow(0);
        QCOMPARE(c->selected(), ids[0]);
        QCOMPARE(w->timeline()->cursor(), c->set().find(ids[0])->begin);
        QTest::mouseClick(review->acceptButton(), Qt::LeftButton);
        const Annotation* accepted = c->set().find(ids[0]);
        QVERIFY(accepted != nullptr);
        QCOMPARE(accepted->tier, std::string(AnnotationController::kReviewTier));
        QCOMPARE(accepted->label, kinds[0].toStdString());
        QCOMPARE(review->table()->rowCount(), 3);
        // Issue 21: the next candidate is selected (the cursor at it) and the count follows.
        QCOMPARE(c->selected(), ids[1]);
        QCOMPARE(w->timeline()->cursor(), c->set().find(ids[1])->begin);
        QVERIFY2(review->status()->text().contains("3 near-fall candidates left"),
                 qPrintable(review->status()->text()));

        QTest::mouseClick(review->rejectButton(), Qt::LeftButton);
        QVERIFY(c->set().find(ids[1]) == nullptr);
        QCOMPARE(review->table()->rowCount(), 2);
        QCOMPARE(c->selected(), ids[2]);
        QVERIFY2(review->status()->text().contains("2 near-fall candidates left"),
                 qPrintable(review->status()->text()));

        // Finding again keeps the accepted one and does not propose it twice.
        QTest::mouseClick(review->findButton(), Qt::LeftButton);
        QVERIFY(settled.wait(30000));
        QCOMPARE(review->table()->rowCount(), 3);
        QVERIFY(c->set().find(ids[0]) != nullptr);

        w->document()->undoStack()->undo(); // the second search
        w->document()->undoStack()->undo(); // the rejection
        QVERIFY(c->set().find(ids[1]) != nullptr);
        w->document()->undoStack()->undo(); // the acceptance
        QCOMPARE(c->set().find(ids[0])->tier, std::string(AnnotationProposals::kNearFallTier));

        // Accepting the fall keeps it a fall.
        const int fallRow = static_cast<int>(kinds.indexOf("fall"));
        review->table()->selectRow(fallRow);
        const std::string fallId = c->selected();
        QTest::mouseClick(review->acceptButton(), Qt::LeftButton);
        QCOMPARE(c->set().find(fallId)->label, std::string("fall"));
        QCOMPARE(c->set().find(fallId)->tier, std::string(AnnotationController::kReviewTier));
    }

    void proposeRepetitions()
    {
        const QString folder = copy("repetitions");
        const auto w = openWindow(folder);
        QVERIFY(w);
        QSignalSpy settled(w->annotations(), &AnnotationWorkspace::proposalsSettled);
        QTest::mouseClick(w->annotations()->panel()->findChild<QToolButton*>("annotationPropose"),
                          Qt::LeftButton);
        QVERIFY(settled.wait(30000));
        std::size_t proposed = 0;
        for (const Annotation& a : controller(*w)->set().annotations()) {
            proposed += a.tier == AnnotationProposals::kRepetitionTier ? 1 : 0;
        }
        QCOMPARE(proposed, std::size_t(5)); // the protocol's five repetitions of ADL 1
        // Accepted: all five in "ADL", the proposals' tier gone, in one undo step.
        auto* accept =
            w->annotations()->panel()->findChild<QToolButton*>("annotationAcceptRepetitions");
        QVERIFY(accept->isEnabled());
        QTest::mouseClick(accept, Qt::LeftButton);
        const AnnotationSet& set = controller(*w)->set();
        QCOMPARE(set.matching({{"ADL"}, {}}).size(), std::size_t(5));
        QVERIFY(std::find(set.tiers().begin(), set.tiers().end(),
                          AnnotationProposals::kRepetitionTier) == set.tiers().end());
        QVERIFY(!accept->isEnabled());
        w->document()->undoStack()->undo();
        QCOMPARE(
            controller(*w)->set().matching({{AnnotationProposals::kRepetitionTier}, {}}).size(),
            std::size_t(5));
    }

    void badAnnotationFileIsNamedAndKept()
    {
        const QString folder = copy("bad");
        const std::filesystem::path file = AnnotationFile::pathIn(folder.toStdString());
        std::filesystem::create_directories(file.parent_path());
        const std::string garbage = R"({"schema_version": 1, "annotations": [ {"id": 3)";
        std::ofstream(file) << garbage;
        auto contentOf = [](const std::filesystem::path& f) {
            std::ifstream in(f);
            return std::string((std::istreambuf_iterator<char>(in)), {});
        };
        {
            const auto w = openWindow(folder);
            QVERIFY(w);
            const QString status = w->annotations()->panel()->status()->text();
            QVERIFY2(status.contains("annotations.json"), qPrintable(status));
            QVERIFY(!w->timeline()->range().isEmpty()); // the rest of the session works
            QTest::qWait(AnnotationController::kAutosaveMs + 300);
            QCOMPARE(contentOf(file), garbage); // not touched without an edit
            w->close();                         // closing writes nothing either
            QCOMPARE(contentOf(file), garbage);
        }
        const auto w = openWindow(folder);
        QVERIFY(w);
        AnnotationController* c = controller(*w);
        QVERIFY(c->create("ADL", {seconds(1.0), seconds(2.0)}).has_value());
        QTRY_VERIFY_WITH_TIMEOUT(!c->hasPendingSave(), 3000);
        // The unreadable file was kept beside the new one, whole.
        std::vector<std::filesystem::path> aside;
        for (const auto& e : std::filesystem::directory_iterator(file.parent_path())) {
            if (e.path().filename().string().rfind("annotations.json.unreadable-", 0) == 0) {
                aside.push_back(e.path());
            }
        }
        QCOMPARE(aside.size(), std::size_t(1));
        QCOMPARE(contentOf(aside.front()), garbage);
        QCOMPARE(AnnotationFile::load(file), c->set());
    }

    void hoveringTheSceneDoesNotRedrawIt()
    {
        const QString folder = copy("hover");
        const auto w = openWindow(folder);
        QVERIFY(w);
        QSignalSpy posed(w->poseWorkspace(), &PoseWorkspace::poseSettled);
        if (!w->poseWorkspace()->isPoseSettled()) {
            QVERIFY(posed.wait(120000));
        }
        QWindow* gl = w->sceneView()->glWindow();
        QTest::mouseMove(gl, QPoint(50, 50));
        // Until the scene is still: the body's first renders (and a held-back one) are done.
        std::size_t before = w->sceneView()->renderCount();
        for (int i = 0; i < 40; ++i) {
            QTest::qWait(500);
            const std::size_t now = w->sceneView()->renderCount();
            if (now == before) {
                break;
            }
            before = now;
        }
        for (int i = 0; i < 20; ++i) {
            QTest::mouseMove(gl, QPoint(60 + 5 * i, 80 + 3 * i));
        }
        QTest::qWait(300);
        QCOMPARE(w->sceneView()->renderCount(), before);
    }

    void exportAClipAndCancelAnother()
    {
        const QString folder = copy("clip");
        const auto w = openWindow(folder);
        QVERIFY(w);
        QSignalSpy posed(w->poseWorkspace(), &PoseWorkspace::poseSettled);
        if (!w->poseWorkspace()->isPoseSettled()) {
            QVERIFY(posed.wait(120000));
        }
        AnnotationController* c = controller(*w);
        QVERIFY(c->create("ADL", {seconds(2.0), seconds(3.5)}).has_value());
        // Issue 21: clips had no lead-in or lead-out. The margins are the user's (remembered).
        struct MarginsForgotten {
            MarginsForgotten() { forget(); } // a run killed before its end left them
            ~MarginsForgotten() { forget(); }
            static void forget()
            {
                QSettings().remove("clips/leadInS");
                QSettings().remove("clips/leadOutS");
            }
        } forgotten;
        ClipExportDialog* d = w->annotations()->exportClip();
        QVERIFY(d != nullptr);
        const QString out = dir_.filePath("from-the-workbench.mp4");
        d->outputEdit()->setText(out);
        QVERIFY(d->arguments().contains("--annotation"));
        QCOMPARE(d->leadInBox()->value(), ClipMargins::kDefaultLeadInS);
        QCOMPARE(d->leadOutBox()->value(), ClipMargins::kDefaultLeadOutS);
        d->leadInBox()->setValue(0.5);
        d->leadOutBox()->setValue(0.5);
        {
            const QStringList a = d->arguments();
            QCOMPARE(a.value(a.indexOf("--lead-in") + 1), QString("0.5"));
            QCOMPARE(a.value(a.indexOf("--lead-out") + 1), QString("0.5"));
        }
        if (qEnvironmentVariableIsSet("INERTIALAB_TEST_SHOTS")) {
            w->annotations()->panel()->parentWidget()->raise();
            w->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") + "/annotating.png");
            d->grab().save(qEnvironmentVariable("INERTIALAB_TEST_SHOTS") + "/clip-dialog.png");
        }
        // The workbench's estimator, root and the rest go to the tool as one settings file of
        // the dialog's own.
        const auto handedSettings = [&] {
            const QStringList a = d->arguments();
            const qsizetype at = a.indexOf("--settings");
            if (at > 0 && at + 1 < a.size()) {
                return ProcessingSettings::load(a[at + 1].toStdString());
            }
            ProcessingSettings missing; // its estimator then says what went wrong
            missing.estimator = "(no --settings in: " + a.join(' ').toStdString() + ")";
            return missing;
        };
        QCOMPARE(handedSettings().estimator, std::string("smoother"));
        // An unsaved mounting correction (typed in the Mounting panel) goes in it; the
        // session's settings stay as they were.
        int back = -1;
        for (const SessionNode& n : w->document()->processed()->session.nodes()) {
            back = n.entry.location == BodyLocation::Back ? n.entry.id : back;
        }
        QVERIFY(back > 0);
        w->poseWorkspace()->mountingPanel()->spinBoxes(back)[1]->setValue(12.0);
        QVERIFY(w->document()->isModified());
        while (!w->poseWorkspace()->isPoseSettled()) { // the clip takes the avatar shown
            QVERIFY(posed.wait(60000));
        }
        QSignalSpy done(d, &ClipExportDialog::finished);
        QTest::mouseClick(d->exportButton(), Qt::LeftButton);
        const ProcessingSettings handed = handedSettings();
        QCOMPARE(handed.corrections, w->document()->settings().corrections);
        QCOMPARE(handed.corrections.at(back).pitchDeg, 12.0);
        QCOMPARE(handed.estimator, w->poseWorkspace()->poseEstimator().toStdString());
        QVERIFY(handed.videoOffsets.empty()); // no videos simulated here
        const std::filesystem::path saved = MountingSettings::pathIn(folder.toStdString());
        QVERIFY(!std::filesystem::exists(saved));
        QVERIFY(done.wait(180000));
        QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(d->status()->text()));
        // 1.5 s and half a second either side, 30 fps.
        QCOMPARE(VideoReader(out.toStdString()).info().frames, std::size_t(75));

        // Cancel stops the tool between frames; nothing is left behind.
        const QString longer = dir_.filePath("cancelled/long.mp4");
        d->rangeChoice()->setChecked(true);
        QVERIFY(!d->leadInBox()->isEnabled()); // a range is the clip itself
        QVERIFY(!d->arguments().contains("--lead-in"));
        d->fromBox()->setValue(0.0);
        d->toBox()->setValue(60.0);
        d->outputEdit()->setText(longer);
        d->start();
        QTRY_VERIFY_WITH_TIMEOUT(d->progress()->value() > 5, 120000);
        d->cancel();
        QVERIFY(done.wait(30000));
        QVERIFY(!done.takeFirst().at(0).toBool());
        QVERIFY(QDir(dir_.filePath("cancelled"))
                    .entryList(QDir::Files | QDir::Hidden | QDir::System)
                    .isEmpty()); // not even the encoder's temporary file
        // The tool itself said it stopped (exit code 130), not just the button.
        QVERIFY2(d->status()->text().contains("Cancelled; nothing was written"),
                 qPrintable(d->status()->text()));
        // The next dialog (this one goes) starts from the margins used.
        ClipExportDialog* again = w->annotations()->exportClip();
        QVERIFY(again != nullptr);
        QCOMPARE(again->leadInBox()->value(), 0.5);
        QCOMPARE(again->leadOutBox()->value(), 0.5);
        again->close();
    }

    void manifestAnnotationsAreTheStartingPoint()
    {
        const QString folder = copy("manifest");
        const std::filesystem::path root = folder.toStdString();
        std::ofstream(root / "labels.csv")
            << "id,tier,label,begin_s,end_s,text,author,created,modified\n"
               "x1,lab,ADL 1,1.000000000,2.500000000,from the lab,lab,,\n";
        nlohmann::json manifest;
        std::ifstream(root / "session.json") >> manifest;
        manifest["annotations"] = "labels.csv";
        std::ofstream(root / "session.json") << manifest.dump(2);
        const auto w = openWindow(folder);
        QVERIFY(w);
        const AnnotationSet& set = controller(*w)->set();
        QCOMPARE(set.annotations().size(), std::size_t(1));
        QCOMPARE(set.annotations().front().text, std::string("from the lab"));
        QCOMPARE(set.annotations().front().end, seconds(2.5));
    }
};

INERTIALAB_GUI_TEST_MAIN(TstAnnotationWorkbench)
#include "tst_annotation_workbench.moc"
