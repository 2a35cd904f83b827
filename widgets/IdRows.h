#pragma once

#include <QString>

#include <string>

class QTableWidget;

/// Tables whose rows stand for annotations: each row's first item holds the id
/// (Qt::UserRole).
namespace inertialab::IdRows {

/// The id of the selected row; empty when none is.
QString selected(const QTableWidget* table);
/// Selects the row with the id and scrolls to it; clears the selection when none has it.
void select(QTableWidget* table, const std::string& id);

} // namespace inertialab::IdRows
