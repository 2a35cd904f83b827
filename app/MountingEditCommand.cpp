#include "app/MountingEditCommand.h"

#include <QObject>

namespace inertialab {

MountingEditCommand::MountingEditCommand(Corrections before, Corrections after, Apply apply,
                                         int node, bool open)
    : before_(std::move(before))
    , after_(std::move(after))
    , apply_(std::move(apply))
    , node_(node)
    , open_(open)
{
    setText(node < 0 ? QObject::tr("mounting corrections reset")
                     : QObject::tr("node %1's mounting correction").arg(node));
}

void MountingEditCommand::undo()
{
    apply_(before_);
}

void MountingEditCommand::redo()
{
    apply_(after_);
}

bool MountingEditCommand::mergeWith(const QUndoCommand* other)
{
    const auto* next = dynamic_cast<const MountingEditCommand*>(other);
    if (next == nullptr || !open_ || node_ < 0 || next->node_ != node_) {
        return false;
    }
    after_ = next->after_;
    open_ = next->open_;
    setObsolete(after_ == before_); // dragged back to where it started: no step at all
    return true;
}

} // namespace inertialab
