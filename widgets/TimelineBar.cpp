#include "widgets/TimelineBar.h"

#include "widgets/TimelineController.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>

namespace inertialab {
namespace {
constexpr TimeNs kStepNs = 10 * kNanosPerMilli;
}

TimelineBar::TimelineBar(TimelineController* timeline, QWidget* parent)
    : QWidget(parent)
    , timeline_(timeline)
    , slider_(new QSlider(Qt::Horizontal, this))
    , time_(new QLabel(this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    layout->addWidget(slider_, 1);
    layout->addWidget(time_);
    slider_->setObjectName("timelineSlider");
    slider_->setToolTip(tr("Session time (drag, or use the arrow keys: 10 ms, Page Up/Down: 1 s)"));
    slider_->setSingleStep(1);
    slider_->setPageStep(static_cast<int>(kNanosPerSecond / kStepNs));
    time_->setMinimumWidth(time_->fontMetrics().horizontalAdvance("0:00:00.000 / 0:00:00.000") + 8);
    time_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);

    connect(timeline_, &TimelineController::rangeChanged, this, &TimelineBar::syncFromController);
    connect(timeline_, &TimelineController::cursorChanged, this, &TimelineBar::syncFromController);
    connect(slider_, &QSlider::valueChanged, this,
            [this](int step) { timeline_->setCursor(timeline_->range().begin + step * kStepNs); });
    syncFromController();
}

void TimelineBar::syncFromController()
{
    const TimeRange range = timeline_->range();
    const QSignalBlocker block(slider_);
    slider_->setEnabled(!range.isEmpty());
    slider_->setRange(0, static_cast<int>(range.duration() / kStepNs));
    slider_->setValue(static_cast<int>((timeline_->cursor() - range.begin) / kStepNs));
    if (range.isEmpty()) {
        time_->setText(tr("no session"));
    } else {
        time_->setText(QString::fromStdString(formatTime(timeline_->cursor() - range.begin) +
                                              " / " + formatTime(range.duration())));
    }
}

} // namespace inertialab
