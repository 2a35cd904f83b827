#include "widgets/MountingPanel.h"

#include "core/body/NodePlacement.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {
constexpr int kSliderStepsPerDeg = 10; ///< sliders move in 0.1 deg
}

MountingPanel::MountingPanel(QWidget* parent)
    : QWidget(parent)
    , rows_(new QWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* note = new QLabel(tr("How much further each node is turned on its segment than "
                               "estimated from standing still, degrees about the segment's "
                               "x (roll), y (pitch), z (yaw). Saved with the session's "
                               "processing settings (Ctrl+S), never in the raw data."),
                            this);
    note->setWordWrap(true);
    layout->addWidget(note);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setWidget(rows_);
    layout->addWidget(scroll, 1);
    auto* reset = new QPushButton(tr("Estimate from standing still"), this);
    reset->setObjectName("estimateMountingButton");
    reset->setToolTip(tr("Drop every correction: the mounts come from the standing window "
                         "again (undoable)"));
    connect(reset, &QPushButton::clicked, this, &MountingPanel::resetRequested);
    layout->addWidget(reset);
    new QGridLayout(rows_);
}

void MountingPanel::setNodes(const std::vector<NodeRow>& nodes)
{
    auto* grid = static_cast<QGridLayout*>(rows_->layout());
    while (QLayoutItem* item = grid->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    byNode_.clear();
    std::vector<NodeRow> ordered = nodes;
    // The trunk's node first: the back node's pitch against the spine is the correction the
    // thesis needed.
    std::stable_partition(ordered.begin(), ordered.end(), [](const NodeRow& n) {
        return NodePlacement::segmentOf(n.location) == Segment::Trunk;
    });
    const std::array<QString, 3> axes = {tr("roll"), tr("pitch"), tr("yaw")};
    int line = 0;
    for (const NodeRow& n : ordered) {
        auto* title = new QLabel(
            QStringLiteral("<span style='color:%1'>&#9632;</span> <b>%2</b>")
                .arg(n.color.name(),
                     tr("Node %1 - %2").arg(n.id).arg(QString::fromStdString(toLabel(n.location)))),
            rows_);
        grid->addWidget(title, line++, 0, 1, 3);
        Row row;
        for (int k = 0; k < 3; ++k) {
            auto* label = new QLabel(axes[static_cast<std::size_t>(k)], rows_);
            auto* spin = new QDoubleSpinBox(rows_);
            spin->setRange(-kLimitDeg, kLimitDeg);
            spin->setDecimals(1);
            spin->setSingleStep(0.5);
            spin->setSuffix(QStringLiteral(" \u00b0"));
            spin->setObjectName(QStringLiteral("mount%1_%2").arg(n.id).arg(k));
            spin->setKeyboardTracking(false);
            auto* slider = new QSlider(Qt::Horizontal, rows_);
            // The window owns the arrow keys (frames) and Home/End; the spin box takes typing.
            slider->setFocusPolicy(Qt::NoFocus);
            spin->installEventFilter(this);
            slider->setRange(static_cast<int>(-kLimitDeg * kSliderStepsPerDeg),
                             static_cast<int>(kLimitDeg * kSliderStepsPerDeg));
            slider->setObjectName(QStringLiteral("mountSlider%1_%2").arg(n.id).arg(k));
            grid->addWidget(label, line, 0);
            grid->addWidget(spin, line, 1);
            grid->addWidget(slider, line, 2);
            ++line;
            const int id = n.id;
            connect(spin, &QDoubleSpinBox::valueChanged, this, [this, id, slider](double v) {
                const QSignalBlocker block(slider);
                slider->setValue(static_cast<int>(std::lround(v * kSliderStepsPerDeg)));
                emitFrom(id, true);
            });
            connect(slider, &QSlider::valueChanged, this, [this, id, spin, slider](int v) {
                const QSignalBlocker block(spin);
                spin->setValue(v / static_cast<double>(kSliderStepsPerDeg));
                emitFrom(id, !slider->isSliderDown());
            });
            connect(slider, &QSlider::sliderReleased, this, [this, id] { emitFrom(id, true); });
            row.spin[static_cast<std::size_t>(k)] = spin;
            row.slider[static_cast<std::size_t>(k)] = slider;
        }
        byNode_[n.id] = row;
    }
    grid->setRowStretch(line, 1);
    grid->setColumnStretch(2, 1);
}

void MountingPanel::setCorrection(int nodeId, const MountingCorrection& c)
{
    const auto it = byNode_.find(nodeId);
    if (it == byNode_.end()) {
        return;
    }
    const std::array<double, 3> v = {c.rollDeg, c.pitchDeg, c.yawDeg};
    for (std::size_t k = 0; k < 3; ++k) {
        const QSignalBlocker a(it->second.spin[k]);
        const QSignalBlocker b(it->second.slider[k]);
        it->second.spin[k]->setValue(v[k]);
        it->second.slider[k]->setValue(static_cast<int>(std::lround(v[k] * kSliderStepsPerDeg)));
    }
}

MountingCorrection MountingPanel::correction(int nodeId) const
{
    const auto it = byNode_.find(nodeId);
    if (it == byNode_.end()) {
        return {};
    }
    return {it->second.spin[0]->value(), it->second.spin[1]->value(), it->second.spin[2]->value()};
}

std::array<QDoubleSpinBox*, 3> MountingPanel::spinBoxes(int nodeId) const
{
    const auto it = byNode_.find(nodeId);
    return it == byNode_.end() ? std::array<QDoubleSpinBox*, 3>{} : it->second.spin;
}

std::array<QSlider*, 3> MountingPanel::sliders(int nodeId) const
{
    const auto it = byNode_.find(nodeId);
    return it == byNode_.end() ? std::array<QSlider*, 3>{} : it->second.slider;
}

bool MountingPanel::eventFilter(QObject* watched, QEvent* event)
{
    // Ctrl+Z and Ctrl+Shift+Z in a spin box are the window's undo and redo of corrections, not
    // the text field's own (which would then commit the old text as a new edit).
    if (event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) ||
            (key->key() == Qt::Key_Z && (key->modifiers() & Qt::ControlModifier))) {
            event->ignore();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void MountingPanel::emitFrom(int nodeId, bool final)
{
    emit correctionEdited(nodeId, correction(nodeId), final);
}

} // namespace inertialab
