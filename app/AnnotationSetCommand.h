#pragma once

#include "core/annotate/AnnotationSet.h"

#include <QUndoCommand>

#include <functional>

namespace inertialab {

/// One undoable annotation edit (create, move, resize, relabel, delete, accept a candidate,
/// proposals replacing a tier). It keeps the whole set before and after: sets are a few
/// hundred annotations at most, and one kind of command then undoes every kind of edit exactly.
class AnnotationSetCommand : public QUndoCommand {
public:
    using Apply = std::function<void(const AnnotationSet&)>;

    AnnotationSetCommand(const QString& text, AnnotationSet before, AnnotationSet after,
                         Apply apply)
        : QUndoCommand(text)
        , before_(std::move(before))
        , after_(std::move(after))
        , apply_(std::move(apply))
    {
    }

    void undo() override { apply_(before_); }
    void redo() override { apply_(after_); }

private:
    AnnotationSet before_;
    AnnotationSet after_;
    Apply apply_;
};

} // namespace inertialab
