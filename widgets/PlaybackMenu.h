#pragma once

#include <QMenu>

namespace inertialab {

class TimelineBar;
class TimelineController;

/// The Playback menu, with the keys of video and annotation tools: Space plays, Left/Right a
/// frame, Shift+Left/Right a second, Home/End, J/K/L shuttle, + and - zoom the visible range.
/// Its shortcuts work anywhere in the window the menu bar belongs to.
class PlaybackMenu : public QMenu {
    Q_OBJECT
public:
    PlaybackMenu(TimelineController* timeline, TimelineBar* bar, QWidget* parent = nullptr);
};

} // namespace inertialab
