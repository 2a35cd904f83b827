#pragma once

#include "core/Time.h"

#include <QWidget>

#include <optional>
#include <vector>

namespace inertialab {

/// A thin band over the visible time range: rests grey, movement orange, the loop range
/// outlined; a click asks to seek there.
class PhaseStrip : public QWidget {
    Q_OBJECT
public:
    struct Phase {
        TimeRange range;
        bool rest = false;
    };

    explicit PhaseStrip(QWidget* parent = nullptr);

    void setPhases(std::vector<Phase> phases);
    void setView(TimeRange view);
    void setLoop(std::optional<TimeRange> loop);
    const std::vector<Phase>& phases() const { return phases_; }
    QSize sizeHint() const override { return {200, 10}; }

signals:
    void seekRequested(inertialab::TimeNs t);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;

private:
    double xOf(TimeNs t) const;

    std::vector<Phase> phases_;
    TimeRange view_;
    std::optional<TimeRange> loop_;
};

} // namespace inertialab
