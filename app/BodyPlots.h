#pragma once

#include "app/SessionDocument.h"
#include "core/body/BodyPose.h"
#include "core/body/SessionPose.h"
#include "widgets/TimeSeriesPlot.h"

#include <QVector>

#include <vector>

namespace inertialab {

/// The Signals dock's plots of the body (what its node choice offers after the nodes): rows
/// ready for TimeSeriesPlot from a computed pose. The angles come from core (JointAngles,
/// SegmentAngles); here they only get their names and colours.
struct BodyPlots {
    QVector<double> t; ///< s of session time, one per frame
    std::vector<TimeSeriesPlot::Row> rows;

    /// The clinical joint angles: legs, arms, trunk and hips, four curves a row.
    static BodyPlots joints(const SessionDocument& document, const PoseTrack& track);
    /// Each node's segment's long axis from the vertical, in the node's colour.
    static BodyPlots inclination(const SessionDocument& document, const PoseTrack& track);
    /// Per node's segment, the angle between the pose and the comparison (as long as both are).
    static BodyPlots difference(const SessionDocument& document, const PoseTrack& track,
                                const std::vector<BodyPose>& comparison);
};

} // namespace inertialab
