#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace inertialab {

class TimelineController;

/// The strip under the 3D view: play/pause, the speed, a slider over the session's time range
/// and the cursor as time (m:ss.mmm) and sample index. Disabled until a session is open. Slider
/// steps are 10 ms.
class TimelineBar : public QWidget {
    Q_OBJECT
public:
    explicit TimelineBar(TimelineController* timeline, QWidget* parent = nullptr);

    QSlider* slider() const { return slider_; }
    QLabel* timeLabel() const { return time_; }
    QToolButton* playButton() const { return play_; }
    QComboBox* speedChoice() const { return speed_; }

private:
    void syncFromController();
    void syncPlayState();

    TimelineController* timeline_;
    QToolButton* play_;
    QComboBox* speed_;
    QSlider* slider_;
    QLabel* time_;
};

} // namespace inertialab
