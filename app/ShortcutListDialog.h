#pragma once

#include <QDialog>

class QTableWidget;

namespace inertialab {

/// Help > Keyboard shortcuts: every action of the window that has a key, with what it does,
/// read from the actions themselves (so the list never goes stale).
class ShortcutListDialog : public QDialog {
    Q_OBJECT
public:
    explicit ShortcutListDialog(QWidget* window);

    QTableWidget* table() const { return table_; }

private:
    QTableWidget* table_;
};

} // namespace inertialab
