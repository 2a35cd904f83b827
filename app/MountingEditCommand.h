#pragma once

#include "core/body/MountingCorrection.h"

#include <QUndoCommand>

#include <functional>
#include <map>

namespace inertialab {

/// One undoable change of the session's mounting corrections (by node id). The edits of one
/// slider drag merge into one command; a completed edit closes it.
class MountingEditCommand : public QUndoCommand {
public:
    using Corrections = std::map<int, MountingCorrection>;
    using Apply = std::function<void(const Corrections&)>;

    /// `node`: the node edited (-1: several, never merged); `open`: more of the same drag
    /// may follow.
    MountingEditCommand(Corrections before, Corrections after, Apply apply, int node, bool open);

    void undo() override;
    void redo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Corrections before_;
    Corrections after_;
    Apply apply_;
    int node_;
    bool open_;
};

} // namespace inertialab
