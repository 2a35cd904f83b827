#pragma once

#include "core/Time.h"
#include "widgets/PhaseStrip.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;
class QVBoxLayout;

namespace inertialab {

class TimelineController;

/// The strip under the 3D view: play/pause, the speed, a slider over the visible time range
/// with the rest and movement phases above it, zoom in and out of that range (around the
/// cursor), loop it, and the cursor as time (m:ss.mmm) and sample index. Disabled until a
/// session is open. Slider steps are 10 ms; a click anywhere on the slider seeks there. Its
/// visible range is the workbench's one: the plots and the annotation track show it too
/// (viewChanged), and a plot the user zooms sets it (setView).
class TimelineBar : public QWidget {
    Q_OBJECT
public:
    explicit TimelineBar(TimelineController* timeline, QWidget* parent = nullptr);

    QSlider* slider() const { return slider_; }
    QLabel* timeLabel() const { return time_; }
    QToolButton* playButton() const { return play_; }
    QComboBox* speedChoice() const { return speed_; }
    QToolButton* loopButton() const { return loop_; }
    PhaseStrip* phaseStrip() const { return strip_; }
    /// The part of the session the slider spans.
    TimeRange view() const { return view_; }

    void setPhases(std::vector<PhaseStrip::Phase> phases);
    /// Puts a widget under the slider, as wide as it (the annotation track); it follows
    /// viewChanged().
    void addTrack(QWidget* track);

signals:
    /// The visible range changed (zoom, paging, a new session).
    void viewChanged(inertialab::TimeRange view);

public slots:
    /// Halves (doubles) the visible range around the cursor; never below 2 s or past the
    /// session.
    void zoomIn();
    void zoomOut();
    /// Shows this part of the session (clamped to it, at least 2 s): what a plot zoomed or
    /// panned by the user asks for.
    void setView(inertialab::TimeRange view);

private:
    void syncFromController();
    void syncPlayState();

    TimelineController* timeline_;
    QToolButton* play_;
    QComboBox* speed_;
    QSlider* slider_;
    QLabel* time_;
    QToolButton* zoomIn_;
    QToolButton* zoomOut_;
    QToolButton* loop_;
    PhaseStrip* strip_;
    QVBoxLayout* track_ = nullptr;
    TimeRange view_;
};

} // namespace inertialab
