#pragma once

#include "core/annotate/AnnotationSet.h"

#include <QWidget>

#include <string>

class QLabel;
class QPushButton;
class QTableWidget;

namespace inertialab {

/// The near-fall review: finds the candidates (the detector's proposals, tier
/// "near-fall candidates") and lists them with their score and reason; each is accepted (it
/// becomes a near-fall annotation in "near-fall review"), rejected (deleted) or adjusted
/// (its edges dragged in the track, or Edit). Selecting one puts the cursor at its begin.
class NearFallReviewPanel : public QWidget {
    Q_OBJECT
public:
    explicit NearFallReviewPanel(QWidget* parent = nullptr);

    void setAnnotations(const AnnotationSet* set);
    void setSelected(const std::string& id);
    void setStatus(const QString& text);

    QTableWidget* table() const { return table_; }
    QPushButton* findButton() const { return find_; }
    QPushButton* acceptButton() const { return accept_; }
    QPushButton* rejectButton() const { return reject_; }
    QLabel* status() const { return status_; }

signals:
    void findRequested();
    void selectRequested(const QString& id);
    void acceptRequested(const QString& id);
    void rejectRequested(const QString& id);
    void editRequested(const QString& id);

private:
    QString selectedId() const;
    /// Accept, Reject and Adjust need a candidate selected.
    void updateButtons();

    const AnnotationSet* set_ = nullptr;
    std::string selected_;
    QPushButton* find_;
    QPushButton* accept_;
    QPushButton* reject_;
    QPushButton* edit_;
    QTableWidget* table_;
    QLabel* status_;
    bool filling_ = false;
};

} // namespace inertialab
