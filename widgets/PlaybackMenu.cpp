#include "widgets/PlaybackMenu.h"

#include "widgets/TimelineBar.h"
#include "widgets/TimelineController.h"

#include <QAction>

namespace inertialab {

PlaybackMenu::PlaybackMenu(TimelineController* timeline, TimelineBar* bar, QWidget* parent)
    : QMenu(tr("&Playback"), parent)
{
    auto add = [this](const QString& text, const QString& name, const QList<QKeySequence>& keys,
                      auto slot) {
        QAction* a = addAction(text, this, slot);
        a->setObjectName(name);
        a->setShortcuts(keys);
        a->setShortcutContext(Qt::WindowShortcut);
    };
    TimelineController* t = timeline;
    add(tr("Play / pause"), "actionPlay", {QKeySequence(Qt::Key_Space)}, [t] { t->togglePlay(); });
    addSeparator();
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
    addSeparator();
    add(tr("Shuttle backwards"), "actionShuttleBack", {QKeySequence(Qt::Key_J)},
        [t] { t->shuttleBackward(); });
    add(tr("Shuttle stop"), "actionShuttleStop", {QKeySequence(Qt::Key_K)},
        [t] { t->shuttleStop(); });
    add(tr("Shuttle forwards"), "actionShuttleForward", {QKeySequence(Qt::Key_L)},
        [t] { t->shuttleForward(); });
    addSeparator();
    add(tr("Zoom in (timeline and plots)"), "actionZoomIn",
        // "+" as typed: Shift+= on most layouts, its own key on a keypad.
        {QKeySequence(Qt::Key_Plus), QKeySequence(Qt::SHIFT | Qt::Key_Plus),
         QKeySequence(Qt::Key_Equal)},
        [bar] { bar->zoomIn(); });
    add(tr("Zoom out"), "actionZoomOut", {QKeySequence(Qt::Key_Minus)}, [bar] { bar->zoomOut(); });
}

} // namespace inertialab
