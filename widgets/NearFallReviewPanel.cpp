#include "widgets/NearFallReviewPanel.h"

#include "core/annotate/AnnotationProposals.h"
#include "widgets/IdRows.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace inertialab {

NearFallReviewPanel::NearFallReviewPanel(QWidget* parent)
    : QWidget(parent)
    , find_(new QPushButton(tr("Find candidates"), this))
    , accept_(new QPushButton(tr("Accept"), this))
    , reject_(new QPushButton(tr("Reject"), this))
    , edit_(new QPushButton(tr("Adjust..."), this))
    , table_(new QTableWidget(0, 5, this))
    , status_(new QLabel(this))
{
    setObjectName("nearFallReview");
    find_->setObjectName("nearFallFind");
    find_->setToolTip(tr("Look for sudden losses of balance followed by a recovery (near-falls) "
                         "or by lying on the floor (falls), from the trunk, waist and leg nodes "
                         "(docs/near-falls.md); earlier candidates are replaced, reviewed ones "
                         "kept"));
    accept_->setObjectName("nearFallAccept");
    accept_->setToolTip(tr("It is what it says (a near-fall, or a fall): keep it as an annotation "
                           "of that kind in the tier \"near-fall review\""));
    reject_->setObjectName("nearFallReject");
    reject_->setToolTip(tr("It is neither: delete the candidate"));
    edit_->setObjectName("nearFallAdjust");
    edit_->setToolTip(tr("Change its begin and end (or drag its edges in the track)"));
    for (auto* b : {find_, accept_, reject_, edit_}) {
        b->setFocusPolicy(Qt::NoFocus);
    }
    table_->setObjectName("nearFallTable");
    table_->setHorizontalHeaderLabels(
        {tr("Begin"), tr("Kind"), tr("Length (s)"), tr("Score"), tr("Reason")});
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    status_->setObjectName("nearFallStatus");
    status_->setWordWrap(true);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(find_);
    buttons->addStretch(1);
    buttons->addWidget(accept_);
    buttons->addWidget(reject_);
    buttons->addWidget(edit_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(buttons);
    layout->addWidget(table_, 1);
    layout->addWidget(status_);

    connect(find_, &QPushButton::clicked, this, &NearFallReviewPanel::findRequested);
    connect(accept_, &QPushButton::clicked, this, [this] {
        if (!selectedId().isEmpty()) {
            emit acceptRequested(selectedId());
        }
    });
    connect(reject_, &QPushButton::clicked, this, [this] {
        if (!selectedId().isEmpty()) {
            emit rejectRequested(selectedId());
        }
    });
    connect(edit_, &QPushButton::clicked, this, [this] {
        if (!selectedId().isEmpty()) {
            emit editRequested(selectedId());
        }
    });
    connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
        updateButtons();
        if (!filling_) {
            emit selectRequested(selectedId());
        }
    });
    setAnnotations(nullptr);
}

void NearFallReviewPanel::updateButtons()
{
    const bool any = !selectedId().isEmpty();
    accept_->setEnabled(any);
    reject_->setEnabled(any);
    edit_->setEnabled(any);
}

QString NearFallReviewPanel::selectedId() const
{
    return IdRows::selected(table_);
}

void NearFallReviewPanel::setStatus(const QString& text)
{
    status_->setText(text);
}

void NearFallReviewPanel::setAnnotations(const AnnotationSet* set)
{
    set_ = set;
    find_->setEnabled(set != nullptr);
    filling_ = true;
    table_->setRowCount(0);
    if (set != nullptr) {
        for (const Annotation& a : set->annotations()) {
            if (a.tier != AnnotationProposals::kNearFallTier) {
                continue;
            }
            // The proposal's text is "score X. reason" (AnnotationProposals::nearFalls).
            QString score;
            QString reason = QString::fromStdString(a.text);
            if (reason.startsWith("score ")) {
                const qsizetype dot = reason.indexOf(". ");
                if (dot > 0) {
                    score = reason.mid(6, dot - 6);
                    reason = reason.mid(dot + 2);
                }
            }
            const int row = table_->rowCount();
            table_->insertRow(row);
            const QStringList cells = {
                QString::fromStdString(formatTime(a.begin)), QString::fromStdString(a.label),
                QString::number(toSeconds(a.end - a.begin), 'f', 2), score, reason};
            for (int c = 0; c < cells.size(); ++c) {
                auto* item = new QTableWidgetItem(cells[c]);
                item->setData(Qt::UserRole, QString::fromStdString(a.id));
                item->setToolTip(reason);
                table_->setItem(row, c, item);
            }
            if (a.id == selected_) {
                table_->selectRow(row);
            }
        }
    }
    filling_ = false;
    updateButtons();
}

void NearFallReviewPanel::setSelected(const std::string& id)
{
    selected_ = id;
    filling_ = true;
    IdRows::select(table_, id);
    filling_ = false;
    updateButtons();
}

} // namespace inertialab
