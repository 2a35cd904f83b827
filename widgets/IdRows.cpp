#include "widgets/IdRows.h"

#include <QTableWidget>

namespace inertialab::IdRows {

QString selected(const QTableWidget* table)
{
    const QList<QTableWidgetItem*> items = table->selectedItems();
    if (items.isEmpty()) {
        return {};
    }
    const QTableWidgetItem* first = table->item(items.front()->row(), 0);
    return first != nullptr ? first->data(Qt::UserRole).toString() : QString();
}

void select(QTableWidget* table, const std::string& id)
{
    table->clearSelection();
    const QString wanted = QString::fromStdString(id);
    for (int row = 0; row < table->rowCount(); ++row) {
        QTableWidgetItem* item = table->item(row, 0);
        if (item != nullptr && item->data(Qt::UserRole).toString() == wanted) {
            table->selectRow(row);
            table->scrollToItem(item);
            return;
        }
    }
}

} // namespace inertialab::IdRows
