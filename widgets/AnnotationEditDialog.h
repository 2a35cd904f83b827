#pragma once

#include "core/annotate/AnnotationSet.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QPlainTextEdit;

namespace inertialab {

/// Edits one annotation: its tier (an existing one or a new name), its label from the
/// vocabulary, begin and end (s, to the millisecond; times left alone keep every ns), and
/// its free text.
class AnnotationEditDialog : public QDialog {
    Q_OBJECT
public:
    AnnotationEditDialog(const Annotation& annotation, const AnnotationSet& set,
                         QWidget* parent = nullptr);

    /// The annotation as edited.
    Annotation result() const;

    QComboBox* tierChoice() const { return tier_; }
    QComboBox* labelChoice() const { return label_; }
    QDoubleSpinBox* beginBox() const { return begin_; }
    QDoubleSpinBox* endBox() const { return end_; }
    QPlainTextEdit* textEdit() const { return text_; }

private:
    Annotation original_;
    QComboBox* tier_;
    QComboBox* label_;
    QDoubleSpinBox* begin_;
    QDoubleSpinBox* end_;
    QPlainTextEdit* text_;
};

} // namespace inertialab
