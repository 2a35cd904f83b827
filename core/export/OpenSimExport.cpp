#include "core/export/OpenSimExport.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/export/ExportFrames.h"
#include "core/export/FixedText.h"

namespace inertialab {
std::optional<std::string_view> OpenSimExport::imuName(Segment segment)
{
    switch (segment) {
    case Segment::Pelvis: return "pelvis_imu";
    case Segment::Trunk: return "torso_imu";
    case Segment::Head: return std::nullopt;
    case Segment::RightUpperArm: return "humerus_r_imu";
    case Segment::RightLowerArm: return "radius_r_imu";
    case Segment::LeftUpperArm: return "humerus_l_imu";
    case Segment::LeftLowerArm: return "radius_l_imu";
    case Segment::RightThigh: return "femur_r_imu";
    case Segment::RightCalf: return "tibia_r_imu";
    case Segment::RightFoot: return "calcn_r_imu";
    case Segment::LeftThigh: return "femur_l_imu";
    case Segment::LeftCalf: return "tibia_l_imu";
    case Segment::LeftFoot: return "calcn_l_imu";
    case Segment::RightHand: return "hand_r_imu";
    case Segment::LeftHand: return "hand_l_imu";
    }
    return std::nullopt;
}

std::string OpenSimExport::imuOrientations(const ProcessedSession& session, const SessionPose& pose,
                                           const std::optional<std::pair<double, double>>& rangeS)
{
    const SynchronizedSession& synced = session.requireSynced();
    // Per IMU: its segment and the node's mount, in the model's segment order.
    struct Imu {
        Segment segment;
        Eigen::Quaterniond mount;
        std::string_view name;
    };
    std::vector<Imu> imus;
    for (Segment s : kAllSegments) {
        const auto name = imuName(s);
        for (std::size_t k = 0; k < pose.nodeIds.size() && name; ++k) {
            if (pose.pose.driver[index(s)] == pose.nodeIds[k] && k < pose.mounts.size()) {
                imus.push_back({s, pose.mounts[k], *name});
            }
        }
    }
    if (imus.empty()) {
        throw Error("no node is on a body of OpenSim's full-body model (the head has none), so "
                    "there is no IMU to export.");
    }
    const std::vector<TimeNs>& all = synced.nodes.front().stream.time;
    const std::vector<TimeNs> time(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                                  all.size(), pose.pose.size())));
    const auto [first, last] = exportFrames(time, rangeS);

    std::string out = "DataRate=";
    appendFixed(out, pose.pose.rateHz, 6);
    out += "\nDataType=Quaternion\nversion=3\nOpenSimVersion=4.5\nendheader\ntime";
    for (const Imu& imu : imus) {
        out.append("\t").append(imu.name);
    }
    out += '\n';
    for (std::size_t i = first; i < last; ++i) {
        appendFixed(out, toSeconds(time[i]), 6);
        for (const Imu& imu : imus) {
            Eigen::Quaterniond q = (pose.pose.poses[i][imu.segment] * imu.mount).normalized();
            if (q.w() < 0.0) {
                q.coeffs() = -q.coeffs();
            }
            out += '\t';
            appendFixed(out, q.w(), 7);
            for (double v : {q.x(), q.y(), q.z()}) {
                out += ',';
                appendFixed(out, v, 7);
            }
        }
        out += '\n';
    }
    return out;
}

} // namespace inertialab
