#include "app/NodeTable.h"

#include <QHeaderView>

namespace inertialab {

NodeTable::NodeTable(QWidget* parent)
    : QTableWidget(0, 9, parent)
{
    setObjectName("nodeTable");
    setHorizontalHeaderLabels({tr("Node"), tr("Location"), tr("Samples"), tr("Duration"),
                               tr("Rate (Hz)"), tr("Missing"), tr("Clipped"), tr("Calibration"),
                               tr("Notes")});
    horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    horizontalHeader()->setStretchLastSection(true);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setSelectionBehavior(QAbstractItemView::SelectRows);
    verticalHeader()->hide();
}

void NodeTable::showSession(const SessionDocument& document)
{
    const auto& nodes = document.session.nodes();
    setRowCount(static_cast<int>(nodes.size()));
    for (int row = 0; row < static_cast<int>(nodes.size()); ++row) {
        const SessionNode& node = nodes[static_cast<std::size_t>(row)];
        const RecordingInspection& r = document.inspections[static_cast<std::size_t>(row)];
        const bool defaults = node.calibration.factoryDefaults && node.recording.raw;
        const QStringList cells = {
            QString::number(node.entry.id),
            QString::fromStdString(toLabel(node.entry.location)),
            QString::number(r.samples),
            QString::fromStdString(formatTime(r.duration)),
            QString::number(r.measuredRateHz, 'f', 2),
            QString::number(r.missingSamples),
            QString::number(r.clippedSamples),
            !node.recording.raw
                ? tr("in physical units (%1)").arg(QString::fromStdString(node.recording.format))
            : defaults ? tr("factory defaults (not calibrated)")
                       : QString::fromStdString(node.calibration.source),
            r.cutOffLine > 0
                ? tr("last line (%1) cut off mid-write: read without it").arg(r.cutOffLine)
                : QString()};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            if ((col == 7 && defaults) || (col == 8 && r.cutOffLine > 0)) {
                item->setForeground(QColor(200, 120, 0));
                item->setToolTip(col == 7 ? tr("No calibration file: values use the factory zero "
                                               "levels and sensitivities and may be off by "
                                               "several percent.")
                                          : tr("The logger stopped in the middle of this line "
                                               "(a battery that died): the samples before it "
                                               "are whole."));
            }
            setItem(row, col, item);
        }
    }
}

} // namespace inertialab
