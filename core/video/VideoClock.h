#pragma once

#include "core/Time.h"

namespace inertialab {

/// A video on the session time base: `offset` is the session time of its first frame, ns
/// (negative when the camera started before the sensors).
struct VideoClock {
    TimeNs offset = 0;

    TimeNs videoTime(TimeNs sessionTime) const { return sessionTime - offset; }
    TimeNs sessionTime(TimeNs videoTime) const { return videoTime + offset; }

    /// "Align on event": the offset that puts the moment seen at `videoEventTime` in the video
    /// (ns from its first frame) at `sessionEventTime` in the data.
    static VideoClock alignedOn(TimeNs sessionEventTime, TimeNs videoEventTime)
    {
        return {sessionEventTime - videoEventTime};
    }
};

} // namespace inertialab
