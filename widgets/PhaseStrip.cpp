#include "widgets/PhaseStrip.h"

#include "widgets/TimeAxis.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace inertialab {

PhaseStrip::PhaseStrip(QWidget* parent)
    : QWidget(parent)
{
    setObjectName("phaseStrip");
    setFixedHeight(10);
    setToolTip(tr("Rest (grey) and movement (orange): every node still, or not; click to seek"));
}

void PhaseStrip::setPhases(std::vector<Phase> phases)
{
    phases_ = std::move(phases);
    update();
}

void PhaseStrip::setView(TimeRange view)
{
    view_ = view;
    update();
}

void PhaseStrip::setLoop(std::optional<TimeRange> loop)
{
    loop_ = loop;
    update();
}

double PhaseStrip::xOf(TimeNs t) const
{
    return TimeAxis{view_, static_cast<double>(width())}.xOf(t);
}

void PhaseStrip::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    for (const Phase& ph : phases_) {
        const double a = std::max(0.0, xOf(ph.range.begin));
        const double b = std::min(static_cast<double>(width()), xOf(ph.range.end));
        if (b <= a) {
            continue;
        }
        p.fillRect(QRectF(a, 1, b - a, height() - 2),
                   ph.rest ? QColor(170, 175, 180) : QColor(235, 140, 40));
    }
    if (loop_) {
        p.setPen(QPen(QColor(40, 110, 220), 2));
        p.drawRect(QRectF(xOf(loop_->begin), 1, xOf(loop_->end) - xOf(loop_->begin), height() - 2));
    }
}

void PhaseStrip::mousePressEvent(QMouseEvent* event)
{
    if (view_.isEmpty() || width() <= 0) {
        return;
    }
    emit seekRequested(TimeAxis{view_, static_cast<double>(width())}.timeAt(event->position().x()));
}

} // namespace inertialab
