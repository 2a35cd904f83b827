#include "widgets/TimelineBar.h"

#include "widgets/TimelineController.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>

#include <array>
#include <cmath>

namespace inertialab {
namespace {
constexpr TimeNs kStepNs = 10 * kNanosPerMilli;
constexpr std::array<double, 7> kSpeeds = {0.1, 0.25, 0.5, 1.0, 2.0, 3.0, 4.0};
} // namespace

TimelineBar::TimelineBar(TimelineController* timeline, QWidget* parent)
    : QWidget(parent)
    , timeline_(timeline)
    , play_(new QToolButton(this))
    , speed_(new QComboBox(this))
    , slider_(new QSlider(Qt::Horizontal, this))
    , time_(new QLabel(this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->addWidget(play_);
    layout->addWidget(speed_);
    layout->addWidget(slider_, 1);
    layout->addWidget(time_);
    play_->setObjectName("playButton");
    play_->setAutoRaise(true);
    play_->setFocusPolicy(Qt::NoFocus);
    speed_->setObjectName("speedChoice");
    speed_->setToolTip(tr("Playback speed (J, K, L shuttle)"));
    speed_->setFocusPolicy(Qt::NoFocus);
    for (double s : kSpeeds) {
        speed_->addItem(QString::number(s) + QStringLiteral("x"), s);
    }
    slider_->setObjectName("timelineSlider");
    slider_->setToolTip(tr("Session time: drag, or Left/Right one frame, Shift+Left/Right one "
                           "second, Home/End, Space to play"));
    slider_->setSingleStep(1);
    slider_->setPageStep(static_cast<int>(kNanosPerSecond / kStepNs));
    // The window's shortcuts own the arrow keys (one frame), so the slider does not take focus.
    slider_->setFocusPolicy(Qt::NoFocus);
    time_->setObjectName("timelineTime");
    time_->setMinimumWidth(
        time_->fontMetrics().horizontalAdvance("0:00:00.000 / 0:00:00.000  sample 000000") + 8);
    time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

    connect(timeline_, &TimelineController::rangeChanged, this, &TimelineBar::syncFromController);
    connect(timeline_, &TimelineController::cursorChanged, this, &TimelineBar::syncFromController);
    connect(timeline_, &TimelineController::playingChanged, this, &TimelineBar::syncPlayState);
    connect(timeline_, &TimelineController::speedChanged, this, &TimelineBar::syncPlayState);
    connect(slider_, &QSlider::valueChanged, this,
            [this](int step) { timeline_->setCursor(timeline_->range().begin + step * kStepNs); });
    connect(play_, &QToolButton::clicked, timeline_, &TimelineController::togglePlay);
    connect(speed_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
        const double s = speed_->itemData(i).toDouble();
        timeline_->setSpeed(timeline_->speed() < 0 ? -s : s);
    });
    syncFromController();
    syncPlayState();
}

void TimelineBar::syncPlayState()
{
    const bool playing = timeline_->isPlaying();
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    play_->setToolTip(playing ? tr("Pause (Space)") : tr("Play (Space)"));
    const double magnitude = std::abs(timeline_->speed());
    const QSignalBlocker block(speed_);
    for (int i = 0; i < speed_->count(); ++i) {
        if (std::abs(speed_->itemData(i).toDouble() - magnitude) < 1e-9) {
            speed_->setCurrentIndex(i);
        }
    }
}

void TimelineBar::syncFromController()
{
    const TimeRange range = timeline_->range();
    const QSignalBlocker block(slider_);
    slider_->setEnabled(!range.isEmpty());
    play_->setEnabled(!range.isEmpty());
    speed_->setEnabled(!range.isEmpty());
    slider_->setRange(0, static_cast<int>(range.duration() / kStepNs));
    slider_->setValue(static_cast<int>((timeline_->cursor() - range.begin) / kStepNs));
    if (range.isEmpty()) {
        time_->setText(tr("no session"));
    } else {
        time_->setText(
            tr("%1 / %2  sample %3")
                .arg(QString::fromStdString(formatTime(timeline_->cursor() - range.begin)),
                     QString::fromStdString(formatTime(range.duration())))
                .arg(timeline_->frameIndex()));
    }
}

} // namespace inertialab
