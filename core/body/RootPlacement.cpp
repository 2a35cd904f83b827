#include "core/body/RootPlacement.h"

#include <algorithm>
#include <array>
#include <optional>

namespace inertialab {

void RootPlacement::apply(const BodyModel& model, RootMotion motion, std::vector<BodyPose>& poses)
{
    Eigen::Vector3d root(0.0, 0.0, model.standingHipHeight());
    if (motion == RootMotion::FixedHip) {
        for (BodyPose& p : poses) {
            p.root = root;
        }
        return;
    }
    // Foot contact: the nodes do not see the feet (Table 5.2 has none), so each foot is taken
    // flat under its ankle and the lower ankle bears the weight and does not slide; each frame
    // the hip moves so that it stays put. When the other ankle becomes the lower one, that foot
    // takes over where it is. No margin: a margin keeps the trailing foot planted while it
    // already swings (which walks the hip backwards), and flickering between two feet that
    // are both down moves nothing, since both stay where they are.
    std::optional<std::size_t> contact;
    Eigen::Vector3d planted = Eigen::Vector3d::Zero();
    for (BodyPose& pose : poses) {
        pose.root = root;
        const auto joints = model.jointPositions(pose);
        std::array<Eigen::Vector3d, 2> points = {joints[index(Segment::RightFoot)],
                                                 joints[index(Segment::LeftFoot)]};
        if (!contact) {
            // Start with the lower foot on the floor, whatever the first posture (lying,
            // sitting), so that the body stands on the floor once it stands up.
            const double lift = BodyModel::kAnkleHeight - std::min(points[0].z(), points[1].z());
            root.z() += lift;
            pose.root = root;
            points[0].z() += lift;
            points[1].z() += lift;
        }
        if (contact) {
            // The foot that bore the weight up to now has not moved.
            const Eigen::Vector3d shift = planted - points[*contact];
            root += shift;
            pose.root = root;
            points[0] += shift;
            points[1] += shift;
        }
        contact = points[1].z() < points[0].z() ? 1 : 0;
        planted = points[*contact];
    }
}

} // namespace inertialab
