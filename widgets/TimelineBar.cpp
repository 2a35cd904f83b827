#include "widgets/TimelineBar.h"

#include "widgets/TimelineController.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProxyStyle>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

namespace inertialab {
namespace {
constexpr TimeNs kStepNs = 10 * kNanosPerMilli;
constexpr TimeNs kMinViewNs = 2 * kNanosPerSecond;

/// The slider's style, but a left click on the groove jumps the handle there.
class SeekOnClickStyle : public QProxyStyle {
public:
    using QProxyStyle::QProxyStyle;
    int styleHint(StyleHint hint, const QStyleOption* option, const QWidget* widget,
                  QStyleHintReturn* returned) const override
    {
        if (hint == QStyle::SH_Slider_AbsoluteSetButtons) {
            return Qt::LeftButton;
        }
        return QProxyStyle::styleHint(hint, option, widget, returned);
    }
};
constexpr std::array<double, 7> kSpeeds = {0.1, 0.25, 0.5, 1.0, 2.0, 3.0, 4.0};
} // namespace

TimelineBar::TimelineBar(TimelineController* timeline, QWidget* parent)
    : QWidget(parent)
    , timeline_(timeline)
    , play_(new QToolButton(this))
    , speed_(new QComboBox(this))
    , slider_(new QSlider(Qt::Horizontal, this))
    , time_(new QLabel(this))
    , zoomIn_(new QToolButton(this))
    , zoomOut_(new QToolButton(this))
    , loop_(new QToolButton(this))
    , strip_(new PhaseStrip(this))
{
    // The buttons on a line of their own, so the time axis (phases, slider, annotation
    // track) has the whole width.
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(play_);
    buttons->addWidget(speed_);
    buttons->addStretch(1);
    buttons->addWidget(zoomOut_);
    buttons->addWidget(zoomIn_);
    buttons->addWidget(loop_);
    buttons->addWidget(time_);
    track_ = new QVBoxLayout(this);
    track_->setContentsMargins(6, 2, 6, 2);
    track_->setSpacing(0);
    track_->addLayout(buttons);
    track_->addWidget(strip_);
    track_->addWidget(slider_);
    for (auto [button, name, text, tip] :
         {std::tuple{zoomIn_, "zoomIn", "+", tr("Zoom in on the cursor (half the range)")},
          std::tuple{zoomOut_, "zoomOut", "-", tr("Zoom out (twice the range)")},
          std::tuple{loop_, "loopButton", "Loop", tr("Play the visible range over and over")}}) {
        button->setObjectName(name);
        button->setText(text);
        button->setToolTip(tip);
        button->setAutoRaise(true);
        button->setFocusPolicy(Qt::NoFocus);
    }
    loop_->setCheckable(true);
    connect(zoomIn_, &QToolButton::clicked, this, &TimelineBar::zoomIn);
    connect(zoomOut_, &QToolButton::clicked, this, &TimelineBar::zoomOut);
    connect(loop_, &QToolButton::toggled, this, [this](bool on) {
        timeline_->setLoop(on ? std::optional<TimeRange>(view_) : std::nullopt);
    });
    connect(timeline_, &TimelineController::loopChanged, this,
            [this](std::optional<TimeRange> loop) {
                strip_->setLoop(loop);
                const QSignalBlocker block(loop_);
                loop_->setChecked(loop.has_value());
            });
    connect(strip_, &PhaseStrip::seekRequested, timeline_, &TimelineController::setCursor);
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
    // A click on the groove seeks there, as in video players (Qt's default pages by a step).
    auto* seekOnClick = new SeekOnClickStyle(slider_->style()->name());
    seekOnClick->setParent(slider_);
    slider_->setStyle(seekOnClick);
    slider_->setToolTip(tr("Session time: click or drag, or Left/Right one frame, Shift+Left/"
                           "Right one second, Home/End, Space to play, + and - to zoom"));
    slider_->setSingleStep(1);
    slider_->setPageStep(static_cast<int>(kNanosPerSecond / kStepNs));
    // The window's shortcuts own the arrow keys (one frame), so the slider does not take focus.
    slider_->setFocusPolicy(Qt::NoFocus);
    time_->setObjectName("timelineTime");
    time_->setMinimumWidth(
        time_->fontMetrics().horizontalAdvance("0:00:00.000 / 0:00:00.000  sample 000000") + 8);
    time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

    connect(timeline_, &TimelineController::rangeChanged, this, [this] {
        view_ = {}; // a new session: all of it, and its phases come with it
        strip_->setPhases({});
        syncFromController();
    });
    connect(timeline_, &TimelineController::cursorChanged, this, &TimelineBar::syncFromController);
    connect(timeline_, &TimelineController::playingChanged, this, &TimelineBar::syncPlayState);
    connect(timeline_, &TimelineController::speedChanged, this, &TimelineBar::syncPlayState);
    connect(slider_, &QSlider::valueChanged, this,
            [this](int step) { timeline_->setCursor(view_.begin + step * kStepNs); });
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

void TimelineBar::setPhases(std::vector<PhaseStrip::Phase> phases)
{
    strip_->setPhases(std::move(phases));
}

void TimelineBar::addTrack(QWidget* track)
{
    track_->addWidget(track);
    emit viewChanged(view_);
}

void TimelineBar::setView(TimeRange view)
{
    const TimeRange range = timeline_->range();
    if (range.isEmpty() || (view.begin == view_.begin && view.end == view_.end)) {
        return; // (what a plot reports back after following this bar)
    }
    // Clamped into the session: a plot that asked for more is told what is shown (even when
    // that is the view it had).
    const TimeNs length =
        std::clamp(view.duration(), std::min(kMinViewNs, range.duration()), range.duration());
    TimeNs begin = std::clamp(view.begin, range.begin, range.end - length);
    view_ = {begin, begin + length};
    strip_->setView(view_);
    emit viewChanged(view_);
    syncFromController();
}

void TimelineBar::zoomIn()
{
    const TimeNs half = view_.duration() / 4;
    const TimeNs c = timeline_->cursor();
    setView({c - half, c + half});
}

void TimelineBar::zoomOut()
{
    const TimeNs c = timeline_->cursor();
    setView({c - view_.duration(), c + view_.duration()});
}

void TimelineBar::syncFromController()
{
    const TimeRange range = timeline_->range();
    // A new session shows all of it; a cursor that leaves the visible range takes the view
    // with it (a page at a time), as playback and stepping go on.
    if (view_.isEmpty() || view_.begin < range.begin || view_.end > range.end) {
        view_ = range;
        strip_->setView(view_);
        emit viewChanged(view_);
    }
    const TimeNs c = timeline_->cursor();
    if (!range.isEmpty() && (c < view_.begin || c > view_.end)) {
        const TimeNs length = view_.duration();
        const TimeNs begin =
            std::clamp(c - (c < view_.begin ? length : 0), range.begin, range.end - length);
        view_ = {begin, begin + length};
        strip_->setView(view_);
        emit viewChanged(view_);
    }
    const QSignalBlocker block(slider_);
    slider_->setEnabled(!range.isEmpty());
    play_->setEnabled(!range.isEmpty());
    speed_->setEnabled(!range.isEmpty());
    zoomIn_->setEnabled(!range.isEmpty());
    zoomOut_->setEnabled(!range.isEmpty());
    loop_->setEnabled(!range.isEmpty());
    slider_->setRange(0, static_cast<int>(view_.duration() / kStepNs));
    slider_->setValue(static_cast<int>((c - view_.begin) / kStepNs));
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
