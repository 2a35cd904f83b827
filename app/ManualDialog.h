#pragma once

#include <QDialog>

class QTextBrowser;

namespace inertialab {

/// Help > User manual: docs/workbench.md, built into the program (a Qt resource) and shown as
/// formatted text, so it is there wherever the program runs and matches its version.
class ManualDialog : public QDialog {
    Q_OBJECT
public:
    explicit ManualDialog(QWidget* parent = nullptr);

    QTextBrowser* browser() const { return browser_; }

private:
    QTextBrowser* browser_;
};

} // namespace inertialab
