#pragma once

#include "core/Time.h"

#include <QUndoCommand>

#include <functional>

namespace inertialab {

/// One undoable change of a video's offset to the sensors (typed, nudged or aligned on an
/// event).
class VideoOffsetCommand : public QUndoCommand {
public:
    using Apply = std::function<void(int camera, TimeNs offset)>;

    VideoOffsetCommand(int camera, TimeNs before, TimeNs after, Apply apply);

    void undo() override { apply_(camera_, before_); }
    void redo() override { apply_(camera_, after_); }

private:
    int camera_;
    TimeNs before_;
    TimeNs after_;
    Apply apply_;
};

} // namespace inertialab
