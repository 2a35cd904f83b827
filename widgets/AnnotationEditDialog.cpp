#include "widgets/AnnotationEditDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QPlainTextEdit>

#include <cmath>

namespace inertialab {
namespace {

QDoubleSpinBox* secondsBox(QWidget* parent, TimeNs t)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setDecimals(3);
    box->setRange(-1e6, 1e6);
    box->setSingleStep(0.02); // one sample at 50 Hz
    box->setSuffix(QStringLiteral(" s"));
    box->setValue(toSeconds(t));
    return box;
}

/// The box's time: the original to the ns when the user left the value alone.
TimeNs timeOf(const QDoubleSpinBox* box, TimeNs original)
{
    const double shown = std::round(toSeconds(original) * 1000.0) / 1000.0;
    if (std::abs(box->value() - shown) < 5e-7) {
        return original;
    }
    return static_cast<TimeNs>(std::llround(box->value() * 1e9));
}

} // namespace

AnnotationEditDialog::AnnotationEditDialog(const Annotation& annotation, const AnnotationSet& set,
                                           QWidget* parent)
    : QDialog(parent)
    , original_(annotation)
    , tier_(new QComboBox(this))
    , label_(new QComboBox(this))
    , begin_(secondsBox(this, annotation.begin))
    , end_(secondsBox(this, annotation.end))
    , text_(new QPlainTextEdit(this))
{
    setWindowTitle(tr("Annotation %1").arg(QString::fromStdString(annotation.id)));
    setObjectName("annotationEditDialog");
    tier_->setEditable(true); // a new name makes a new tier
    tier_->setObjectName("annotationTier");
    for (const std::string& t : set.tiers()) {
        tier_->addItem(QString::fromStdString(t));
    }
    tier_->setCurrentText(QString::fromStdString(annotation.tier));
    label_->setObjectName("annotationLabel");
    for (const VocabularyEntry& e : set.vocabulary().entries()) {
        label_->addItem(QString::fromStdString(e.value));
        label_->setItemData(label_->count() - 1, QString::fromStdString(e.description),
                            Qt::ToolTipRole);
    }
    label_->setCurrentText(QString::fromStdString(annotation.label));
    begin_->setObjectName("annotationBegin");
    end_->setObjectName("annotationEnd");
    text_->setObjectName("annotationText");
    text_->setPlainText(QString::fromStdString(annotation.text));
    text_->setTabChangesFocus(true);
    // The end never before the begin.
    connect(begin_, &QDoubleSpinBox::valueChanged, this, [this](double b) {
        if (end_->value() < b) {
            end_->setValue(b);
        }
    });
    connect(end_, &QDoubleSpinBox::valueChanged, this, [this](double e) {
        if (begin_->value() > e) {
            begin_->setValue(e);
        }
    });

    auto* form = new QFormLayout(this);
    form->addRow(tr("&Tier"), tier_);
    form->addRow(tr("&Label"), label_);
    form->addRow(tr("&Begin"), begin_);
    form->addRow(tr("&End"), end_);
    form->addRow(tr("Te&xt"), text_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

Annotation AnnotationEditDialog::result() const
{
    Annotation a = original_;
    a.tier = tier_->currentText().trimmed().toStdString();
    a.label = label_->currentText().toStdString();
    a.begin = timeOf(begin_, original_.begin);
    a.end = timeOf(end_, original_.end);
    a.text = text_->toPlainText().toStdString();
    return a;
}

} // namespace inertialab
