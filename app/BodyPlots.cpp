#include "app/BodyPlots.h"

#include "core/body/NodePlacement.h"
#include "core/body/SegmentAngles.h"
#include "widgets/NodePalette.h"

#include <algorithm>

namespace inertialab {
namespace {

QVector<double> timesOf(const SessionDocument& document, const PoseTrack& track, std::size_t n)
{
    QVector<double> t(static_cast<qsizetype>(n));
    for (std::size_t i = 0; i < n; ++i) {
        t[static_cast<qsizetype>(i)] =
            toSeconds(document.range.begin) + static_cast<double>(i) / track.rateHz;
    }
    return t;
}

template <typename Key> QString nameOf(Key key)
{
    return QString::fromUtf8(toKey(key).data()).replace('_', ' ');
}

/// One curve per node, on its segment, in the node's colour: `angles(segment)` in degrees.
template <typename Angles>
TimeSeriesPlot::Row perNodeRow(const SessionDocument& document, const QString& label, Angles angles)
{
    TimeSeriesPlot::Row row{label, {}};
    const auto& nodes = document.session.nodes();
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        const Segment s = NodePlacement::segmentOf(nodes[k].entry.location);
        const std::vector<double> y = angles(s);
        row.series.push_back(
            {nameOf(s), nodeColor(static_cast<int>(k)), QVector<double>(y.begin(), y.end())});
    }
    return row;
}

} // namespace

BodyPlots BodyPlots::joints(const SessionDocument& document, const PoseTrack& track)
{
    // The same four hues in every row, named in each row's legend.
    const QColor right(38, 110, 210);
    const QColor left(220, 110, 30);
    const QColor third(40, 160, 60);
    const QColor fourth(150, 60, 170);
    const std::size_t n = track.size();
    auto series = [&](JointAngle a, const QColor& c) {
        QVector<double> y(static_cast<qsizetype>(n));
        for (std::size_t i = 0; i < n; ++i) {
            y[static_cast<qsizetype>(i)] = track.angles[i][a];
        }
        return TimeSeriesPlot::Series{nameOf(a), c, std::move(y)};
    };
    BodyPlots plots{timesOf(document, track, n), {}};
    plots.rows.push_back(
        {QObject::tr("legs (deg)"),
         {series(JointAngle::RightHipFlexion, right), series(JointAngle::LeftHipFlexion, left),
          series(JointAngle::RightKneeFlexion, third),
          series(JointAngle::LeftKneeFlexion, fourth)}});
    plots.rows.push_back(
        {QObject::tr("arms (deg)"),
         {series(JointAngle::RightElbowFlexion, right), series(JointAngle::LeftElbowFlexion, left),
          series(JointAngle::RightShoulderElevation, third),
          series(JointAngle::LeftShoulderElevation, fourth)}});
    plots.rows.push_back(
        {QObject::tr("trunk, hips (deg)"),
         {series(JointAngle::TrunkInclination, right), series(JointAngle::TrunkLateralBend, left),
          series(JointAngle::RightHipAbduction, third),
          series(JointAngle::LeftHipAbduction, fourth)}});
    // Only where tracked (both segments with nodes): without foot or hand nodes the feet and
    // hands follow the calves and forearms and read 0. One row for both, so that the plot keeps
    // four rows at most.
    auto tracked = [&track](JointAngle a) {
        const auto [proximal, distal] = segmentsOf(a);
        return track.tracked(proximal) && track.tracked(distal);
    };
    const bool ankles =
        tracked(JointAngle::RightAnkleDorsiflexion) || tracked(JointAngle::LeftAnkleDorsiflexion);
    const bool wrists =
        tracked(JointAngle::RightWristFlexion) || tracked(JointAngle::LeftWristFlexion);
    if (ankles || wrists) {
        TimeSeriesPlot::Row row{ankles && wrists ? QObject::tr("ankles, wrists (deg)")
                                : ankles         ? QObject::tr("ankles (deg)")
                                                 : QObject::tr("wrists (deg)"),
                                {}};
        const std::array<QColor, 4> hues = {right, left, third, fourth};
        std::size_t hue = 0;
        if (ankles) {
            row.series.push_back(series(JointAngle::RightAnkleDorsiflexion, hues[hue++]));
            row.series.push_back(series(JointAngle::LeftAnkleDorsiflexion, hues[hue++]));
        }
        if (wrists) {
            row.series.push_back(series(JointAngle::RightWristFlexion, hues[hue++]));
            row.series.push_back(series(JointAngle::LeftWristFlexion, hues[hue++]));
        }
        plots.rows.push_back(std::move(row));
    }
    return plots;
}

BodyPlots BodyPlots::inclination(const SessionDocument& document, const PoseTrack& track)
{
    const BodyModel model(document.session.manifest().segmentLengths);
    BodyPlots plots{timesOf(document, track, track.size()), {}};
    plots.rows.push_back(perNodeRow(document, QObject::tr("inclination (deg)"), [&](Segment s) {
        return SegmentAngles::inclinationDeg(track.poses, model, s);
    }));
    return plots;
}

BodyPlots BodyPlots::difference(const SessionDocument& document, const PoseTrack& track,
                                const std::vector<BodyPose>& comparison)
{
    BodyPlots plots{timesOf(document, track, std::min(track.size(), comparison.size())), {}};
    plots.rows.push_back(
        perNodeRow(document, QObject::tr("angle to the comparison (deg)"), [&](Segment s) {
            return SegmentAngles::differenceDeg(track.poses, comparison, s);
        }));
    return plots;
}

} // namespace inertialab
