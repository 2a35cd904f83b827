#pragma once

#include "core/body/MountingCorrection.h"
#include "core/io/BodyLocation.h"

#include <QColor>
#include <QWidget>

#include <map>
#include <vector>

class QDoubleSpinBox;
class QSlider;

namespace inertialab {

/// Per-node mounting corrections (roll, pitch, yaw in degrees about the segment's axes), each
/// as a spin box and a slider, the back node first (thesis 6.3.2: its pitch matters most).
/// Emits every change while a slider is dragged, so the avatar can follow; `final` is true when
/// an edit is complete (spin box edited, slider released), for undo.
class MountingPanel : public QWidget {
    Q_OBJECT
public:
    struct NodeRow {
        int id = 0;
        BodyLocation location = BodyLocation::Waist;
        QColor color;
    };
    static constexpr double kLimitDeg = 180.0;

    explicit MountingPanel(QWidget* parent = nullptr);

    /// One row per node; corrections all zero.
    void setNodes(const std::vector<NodeRow>& nodes);
    /// Shows a correction without emitting anything (undo, loading).
    void setCorrection(int nodeId, const MountingCorrection& c);
    MountingCorrection correction(int nodeId) const;
    /// The spin boxes of a node: roll, pitch, yaw (tests drive them as a user would).
    std::array<QDoubleSpinBox*, 3> spinBoxes(int nodeId) const;
    std::array<QSlider*, 3> sliders(int nodeId) const;

signals:
    void correctionEdited(int nodeId, inertialab::MountingCorrection c, bool final);
    /// "Estimate from standing still": drop every correction, back to the automatic mounts.
    void resetRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Row {
        std::array<QDoubleSpinBox*, 3> spin{};
        std::array<QSlider*, 3> slider{};
    };
    void emitFrom(int nodeId, bool final);

    QWidget* rows_;
    std::map<int, Row> byNode_;
};

} // namespace inertialab
