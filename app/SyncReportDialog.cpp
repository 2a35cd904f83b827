#include "app/SyncReportDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include <numbers>

namespace inertialab {
namespace {

void setRow(QTableWidget* table, int row, const QStringList& cells)
{
    for (int c = 0; c < cells.size(); ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        table->setItem(row, c, item);
    }
}

} // namespace

SyncReportDialog::SyncReportDialog(QWidget* parent)
    : QDialog(parent)
    , summary_(new QLabel(this))
    , nodes_(new QTableWidget(this))
    , zero_(new QTableWidget(this))
{
    setWindowTitle(tr("Synchronization report"));
    setObjectName("syncReportDialog");
    nodes_->setObjectName("syncNodeTable");
    summary_->setWordWrap(true);
    nodes_->setColumnCount(10);
    nodes_->setHorizontalHeaderLabels(
        {tr("Node"), tr("Location"), tr("Method"), tr("Delay (samples)"), tr("Delay (ms)"),
         tr("Motion start"), tr("Confidence"), tr("Events"), tr("Bridged"), tr("Warnings")});
    nodes_->horizontalHeader()->setStretchLastSection(true);
    nodes_->horizontalHeaderItem(6)->setToolTip(
        tr("How surely the motion starts decide this node's alignment over the next best one: "
           "1 - 0.5^k, k the starts that match this alignment and not the other (a tie decided "
           "by closeness, or by the first movement after the still lead-in, counts as one). "
           "0.50 with every start matched means another alignment, a counter wrap or a period "
           "of the movement away, matched them as well, and the first movements decided. 1 for "
           "the reference and for nodes on a shared clock."));
    nodes_->horizontalHeaderItem(7)->setToolTip(
        tr("Motion starts matched with the reference's, of those compared"));
    // Warnings wrap in their column (the last, as wide as the dialog leaves) instead of
    // being cut off; each row grows to show them.
    nodes_->setWordWrap(true);
    zero_->setColumnCount(8);
    zero_->setHorizontalHeaderLabels({tr("Node"), tr("Location"), tr("Before x"), tr("Before y"),
                                      tr("Before z"), tr("After x"), tr("After y"), tr("After z")});
    for (QTableWidget* t : {nodes_, zero_}) {
        t->verticalHeader()->hide();
        t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
        t->setSelectionBehavior(QAbstractItemView::SelectRows);
    }
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(nodes_, 3);
    layout->addWidget(new QLabel(tr("Zero error: mean gyro rate at rest, deg/s, before and after "
                                    "compensation (thesis Table 6.1)"),
                                 this));
    layout->addWidget(zero_, 2);
    layout->addWidget(buttons);
    resize(1040, 720);
}

void SyncReportDialog::show(const SyncReport* report, const QString& error)
{
    nodes_->setRowCount(0);
    zero_->setRowCount(0);
    if (!report) {
        summary_->setText(error.isEmpty() ? tr("No session is open.")
                                          : tr("The nodes could not be synchronized: %1\nThe "
                                               "signals are shown on each node's own clock.")
                                                .arg(error));
        QDialog::show();
        return;
    }
    const double rate = report->rateHz;
    summary_->setText(
        tr("Reference node %1. Every node covers samples %2 to %3 of the first-started node "
           "(%4 s); the timeline's 0:00 is the first of them. Delays count from the node that "
           "started first.")
            .arg(report->referenceId)
            .arg(report->commonBeginSample)
            .arg(report->commonEndSample)
            .arg(static_cast<double>(report->commonEndSample - report->commonBeginSample) / rate, 0,
                 'f', 2));
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    const int n = static_cast<int>(report->nodes.size());
    nodes_->setRowCount(n);
    zero_->setRowCount(n);
    for (int row = 0; row < n; ++row) {
        const NodeSyncReport& r = report->nodes[static_cast<std::size_t>(row)];
        QStringList warnings;
        for (const std::string& w : r.warnings) {
            warnings << QString::fromStdString(w);
        }
        const QString location = QString::fromStdString(toLabel(r.location));
        setRow(nodes_, row,
               {QString::number(r.id), location, QString::fromStdString(toKey(r.method)),
                QString::number(r.delaySamples), QString::number(r.delayMs, 'f', 0),
                r.moves ? QString::number(r.motionStartSample) : QStringLiteral("-"),
                QString::number(r.confidence, 'f', 2),
                QStringLiteral("%1/%2").arg(r.eventsMatched).arg(r.eventsCompared),
                QString::number(r.bridgedSamples), warnings.join(' ')});
        if (!warnings.isEmpty()) {
            nodes_->item(row, 9)->setToolTip(warnings.join('\n'));
        }
        const Eigen::Vector3d b = r.zeroError.before * kDegPerRad;
        const Eigen::Vector3d a = r.zeroError.after * kDegPerRad;
        setRow(zero_, row,
               {QString::number(r.id), location, QString::number(b.x(), 'f', 3),
                QString::number(b.y(), 'f', 3), QString::number(b.z(), 'f', 3),
                QString::number(a.x(), 'f', 3), QString::number(a.y(), 'f', 3),
                QString::number(a.z(), 'f', 3)});
    }
    for (int c = 0; c + 1 < nodes_->columnCount(); ++c) {
        nodes_->resizeColumnToContents(c);
    }
    nodes_->resizeRowsToContents();
    zero_->resizeColumnsToContents();
    QDialog::show();
}

} // namespace inertialab
