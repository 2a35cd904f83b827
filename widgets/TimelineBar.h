#pragma once

#include <QWidget>

class QLabel;
class QSlider;

namespace inertialab {

class TimelineController;

/// The strip under the 3D view: a slider over the session's time range and the cursor time.
/// Disabled until a session is open. Slider steps are 10 ms.
class TimelineBar : public QWidget {
    Q_OBJECT
public:
    explicit TimelineBar(TimelineController* timeline, QWidget* parent = nullptr);

    QSlider* slider() const { return slider_; }
    QLabel* timeLabel() const { return time_; }

private:
    void syncFromController();

    TimelineController* timeline_;
    QSlider* slider_;
    QLabel* time_;
};

} // namespace inertialab
