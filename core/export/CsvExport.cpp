#include "core/export/CsvExport.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/export/ExportFrames.h"
#include "core/export/FixedText.h"

#include <cmath>

namespace inertialab {
namespace {

/// Appends v after a comma, unless it starts the line.
void appendNumber(std::string& out, double v, int decimals, bool first = false)
{
    if (!first) {
        out.push_back(',');
    }
    appendFixed(out, v, decimals);
}

std::string headerOf(const CsvExportOptions& options)
{
    std::string out;
    for (const std::string& line : options.provenance) {
        out += "# " + line + '\n';
    }
    return out;
}

} // namespace

std::string_view toKey(ExportWhat what)
{
    switch (what) {
    case ExportWhat::Signals: return "signals";
    case ExportWhat::Orientations: return "orientations";
    case ExportWhat::JointAngles: return "joint-angles";
    case ExportWhat::Positions: return "positions";
    }
    return "unknown";
}

std::optional<ExportWhat> exportWhatFromKey(std::string_view key)
{
    for (ExportWhat w : {ExportWhat::Signals, ExportWhat::Orientations, ExportWhat::JointAngles,
                         ExportWhat::Positions}) {
        if (toKey(w) == key) {
            return w;
        }
    }
    return std::nullopt;
}

std::string CsvExport::text(const ProcessedSession& session, const SessionPose* pose,
                            const CsvExportOptions& options)
{
    const SynchronizedSession& synced = session.requireSynced();
    if (synced.nodes.empty()) {
        throw Error("the session has no nodes to export.");
    }
    const std::vector<TimeNs>& time = synced.nodes.front().stream.time;
    std::string out = headerOf(options);
    out += "time_s";

    if (options.what == ExportWhat::Signals) {
        std::size_t n = time.size();
        for (std::size_t k = 0; k < synced.nodes.size(); ++k) {
            n = std::min(n, synced.nodes[k].stream.size());
            const std::string key(toKey(session.session.nodes()[k].entry.location));
            for (const char* q : {"acc", "gyr"}) {
                for (const char* axis : {"x", "y", "z"}) {
                    out.append(",").append(key).append("_").append(q).append("_").append(axis);
                    out.append(q[0] == 'a' ? "_m_per_s2" : "_rad_per_s");
                }
            }
        }
        out += '\n';
        const std::vector<TimeNs> shared(time.begin(),
                                         time.begin() + static_cast<std::ptrdiff_t>(n));
        const auto [first, last] = exportFrames(shared, options.rangeS);
        for (std::size_t i = first; i < last; ++i) {
            appendNumber(out, toSeconds(time[i]), 6, true);
            for (const SynchronizedNode& node : synced.nodes) {
                for (int a = 0; a < 3; ++a) {
                    appendNumber(out, node.stream.acc[i][a], 6);
                }
                for (int a = 0; a < 3; ++a) {
                    appendNumber(out, node.stream.gyr[i][a], 6);
                }
            }
            out += '\n';
        }
        return out;
    }

    if (pose == nullptr) {
        throw Error("the body is needed for " + std::string(toKey(options.what)) + ".");
    }
    const PoseTrack& track = pose->pose;
    std::vector<JointAngle> angles;
    switch (options.what) {
    case ExportWhat::Orientations:
        for (Segment s : kAllSegments) {
            for (const char* c : {"qw", "qx", "qy", "qz"}) {
                out.append(",").append(toKey(s)).append("_").append(c);
            }
        }
        break;
    case ExportWhat::Positions:
        for (Segment s : kAllSegments) {
            for (const char* c : {"x", "y", "z"}) {
                out.append(",").append(toKey(s)).append("_joint_").append(c).append("_m");
            }
        }
        break;
    case ExportWhat::JointAngles:
        for (JointAngle j : kAllJointAngles) {
            const auto [proximal, distal] = segmentsOf(j);
            if (track.tracked(proximal) && track.tracked(distal)) {
                angles.push_back(j);
                out.append(",").append(toKey(j)).append("_deg");
            }
        }
        if (angles.empty()) {
            throw Error("no joint angle can be exported: each needs nodes on both its segments "
                        "(docs/body.md), and this session has none such.");
        }
        break;
    case ExportWhat::Signals: break;
    }
    out += '\n';
    const std::vector<TimeNs> frames(
        time.begin(),
        time.begin() + static_cast<std::ptrdiff_t>(std::min(time.size(), track.size())));
    const auto [first, last] = exportFrames(frames, options.rangeS);
    for (std::size_t i = first; i < last; ++i) {
        appendNumber(out, toSeconds(time[i]), 6, true);
        switch (options.what) {
        case ExportWhat::Orientations:
            for (Segment s : kAllSegments) {
                Eigen::Quaterniond q = track.poses[i][s];
                if (q.w() < 0.0) {
                    q.coeffs() = -q.coeffs(); // w >= 0, as the ground truth writes them
                }
                for (double v : {q.w(), q.x(), q.y(), q.z()}) {
                    appendNumber(out, v, 7);
                }
            }
            break;
        case ExportWhat::Positions:
            for (Segment s : kAllSegments) {
                for (int a = 0; a < 3; ++a) {
                    appendNumber(out, track.joints[i][index(s)][a], 5);
                }
            }
            break;
        case ExportWhat::JointAngles:
            for (JointAngle j : angles) {
                appendNumber(out, track.angles[i][j], 4);
            }
            break;
        case ExportWhat::Signals: break;
        }
        out += '\n';
    }
    return out;
}

} // namespace inertialab
