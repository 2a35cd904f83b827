#include "app/VideoOffsetCommand.h"

#include <QObject>

namespace inertialab {

VideoOffsetCommand::VideoOffsetCommand(int camera, TimeNs before, TimeNs after, Apply apply)
    : QUndoCommand(QObject::tr("Video offset %1 s").arg(toSeconds(after), 0, 'f', 3))
    , camera_(camera)
    , before_(before)
    , after_(after)
    , apply_(std::move(apply))
{
}

} // namespace inertialab
