#include "app/ManualDialog.h"

#include <QDialogButtonBox>
#include <QFile>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace inertialab {

ManualDialog::ManualDialog(QWidget* parent)
    : QDialog(parent)
    , browser_(new QTextBrowser(this))
{
    setWindowTitle(tr("InertiaLab: the workbench"));
    setObjectName("manual");
    QFile file(QStringLiteral(":/docs/workbench.md"));
    if (file.open(QIODevice::ReadOnly)) {
        browser_->setMarkdown(QString::fromUtf8(file.readAll()));
    } else {
        browser_->setPlainText(tr("The manual is not built into this program; it is "
                                  "docs/workbench.md in the sources."));
    }
    browser_->setOpenExternalLinks(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(browser_);
    layout->addWidget(buttons);
    resize(900, 760);
}

} // namespace inertialab
