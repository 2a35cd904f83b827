#include "core/simulate/BvhMotion.h"

#include "core/Error.h"
#include "core/simulate/MinimumJerk.h"

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {

constexpr double kTailS = 3.0; ///< still after the last repetition, s
constexpr double kHoldS = 1.0; ///< the clip's last pose held, s
constexpr double kRestS = 5.0; ///< standing between repetitions (the protocol's rest), s

/// Uniform cubic B-spline basis at u in [0, 1) for control points i-1, i, i+1, i+2.
std::array<double, 4> bspline(double u)
{
    const double u2 = u * u;
    const double u3 = u2 * u;
    return {(1 - 3 * u + 3 * u2 - u3) / 6.0, (4 - 6 * u2 + 3 * u3) / 6.0,
            (1 + 3 * u + 3 * u2 - 3 * u3) / 6.0, u3 / 6.0};
}

Eigen::Vector3d logMap(const Eigen::Quaterniond& q)
{
    Eigen::Quaterniond p = q;
    if (p.w() < 0.0) {
        p.coeffs() = -p.coeffs();
    }
    const Eigen::AngleAxisd a(p);
    return a.axis() * a.angle();
}

Eigen::Quaterniond expMap(const Eigen::Vector3d& v)
{
    const double angle = v.norm();
    if (angle < 1e-12) {
        return Eigen::Quaterniond::Identity();
    }
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

/// Joint that the bone of `joint` ends at: the child named for the next segment, else the
/// first child, else the End Site.
Eigen::Vector3d boneVector(const BvhFile& bvh, int joint, int preferredChild)
{
    const BvhFile::Joint& j = bvh.joints()[static_cast<std::size_t>(joint)];
    if (preferredChild >= 0 &&
        bvh.joints()[static_cast<std::size_t>(preferredChild)].parent == joint) {
        return bvh.joints()[static_cast<std::size_t>(preferredChild)].offset;
    }
    for (int c : j.children) {
        const Eigen::Vector3d& o = bvh.joints()[static_cast<std::size_t>(c)].offset;
        if (o.norm() > 1e-9) {
            return o;
        }
    }
    return j.endSite ? *j.endSite : Eigen::Vector3d(0, 1, 0);
}

/// Where a joint's bone starts, seen from its parent: its offset, or where it sits at zero
/// offset (CMU's finger base sits on the wrist), its first child's or End Site's.
Eigen::Vector3d reach(const BvhFile& bvh, int joint)
{
    const BvhFile::Joint& j = bvh.joints()[static_cast<std::size_t>(joint)];
    if (j.offset.norm() > 1e-9) {
        return j.offset;
    }
    if (!j.children.empty()) {
        return reach(bvh, j.children.front());
    }
    return j.endSite ? *j.endSite : Eigen::Vector3d::Zero();
}

/// The hand's bone: towards the middle finger's base where the skeleton names it (Mixamo's
/// first child is the thumb; CMU's finger base leads to its index finger), else the mean of the
/// children, else the End Site, else in line with the forearm.
Eigen::Vector3d handBone(const BvhFile& bvh, int hand)
{
    const BvhFile::Joint& j = bvh.joints()[static_cast<std::size_t>(hand)];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int c : j.children) {
        const std::string& name = bvh.joints()[static_cast<std::size_t>(c)].name;
        Eigen::Vector3d r = reach(bvh, c);
        if ((name.find("Middle") != std::string::npos ||
             name.find("FingerBase") != std::string::npos) &&
            r.norm() > 1e-9) {
            return r;
        }
        sum += r;
    }
    if (sum.norm() > 1e-9) {
        return sum;
    }
    return j.endSite && j.endSite->norm() > 1e-9 ? *j.endSite : j.offset;
}

/// Walks down from `from` through joints whose offset is zero (e.g. CMU's LHipJoint) until the
/// joint named `to`; returns the summed offset along the way.
double chainLength(const BvhFile& bvh, int from, int to)
{
    double length = 0.0;
    for (int j = to; j >= 0 && j != from; j = bvh.joints()[static_cast<std::size_t>(j)].parent) {
        length += bvh.joints()[static_cast<std::size_t>(j)].offset.norm();
    }
    return length;
}

} // namespace

Eigen::Matrix3d BvhMotion::bvhToEarth()
{
    Eigen::Matrix3d c;
    c << 0, 0, 1, // earth x (forward) = BVH z
        1, 0, 0,  // earth y (left) = BVH x
        0, 1, 0;  // earth z (up) = BVH y
    return c;
}

const std::vector<std::string>& BvhMotion::candidateNames(Segment s)
{
    static const std::array<std::vector<std::string>, kSegmentCount> names = {{
        {"Hips", "hip", "Hip", "pelvis", "Pelvis", "mixamorig:Hips"},
        {"Spine", "Spine1", "Chest", "chest", "abdomen", "spine", "mixamorig:Spine"},
        {"Neck", "Head", "neck", "head", "mixamorig:Neck"},
        {"RightArm", "RightUpArm", "rShldr", "RightShoulder", "mixamorig:RightArm"},
        {"RightForeArm", "RightLowArm", "rForeArm", "mixamorig:RightForeArm"},
        {"LeftArm", "LeftUpArm", "lShldr", "LeftShoulder", "mixamorig:LeftArm"},
        {"LeftForeArm", "LeftLowArm", "lForeArm", "mixamorig:LeftForeArm"},
        {"RightUpLeg", "RightHip", "rThigh", "RightUpperLeg", "mixamorig:RightUpLeg"},
        {"RightLeg", "RightKnee", "rShin", "RightLowerLeg", "mixamorig:RightLeg"},
        {"RightFoot", "RightAnkle", "rFoot", "mixamorig:RightFoot"},
        {"LeftUpLeg", "LeftHip", "lThigh", "LeftUpperLeg", "mixamorig:LeftUpLeg"},
        {"LeftLeg", "LeftKnee", "lShin", "LeftLowerLeg", "mixamorig:LeftLeg"},
        {"LeftFoot", "LeftAnkle", "lFoot", "mixamorig:LeftFoot"},
        {"RightHand", "RightWrist", "rHand", "mixamorig:RightHand"},
        {"LeftHand", "LeftWrist", "lHand", "mixamorig:LeftHand"},
    }};
    return names[index(s)];
}

BvhMotion BvhMotion::load(const std::filesystem::path& file, const BodyModel& model, double leadInS,
                          int repetitions)
{
    const BvhFile bvh = BvhFile::load(file);
    try {
        return {bvh, model, leadInS, file.filename().string(), repetitions};
    } catch (const FormatError& e) {
        throw FormatError(e.sentence(), file);
    }
}

BvhMotion::BvhMotion(const BvhFile& bvh, const BodyModel& model, double leadInS,
                     const std::string& name, int repetitions)
    : frameTime_(bvh.frameTime())
    , leadInS_(leadInS)
    , repetitions_(std::max(1, repetitions))
{
    for (Segment s : kAllSegments) {
        int found = -1;
        for (const std::string& candidate : candidateNames(s)) {
            found = bvh.find(candidate);
            if (found >= 0) {
                break;
            }
        }
        if (found < 0 && (s == Segment::RightHand || s == Segment::LeftHand)) {
            // A skeleton without hands: they follow the forearms, as untracked segments do.
            const Segment forearm =
                s == Segment::RightHand ? Segment::RightLowerArm : Segment::LeftLowerArm;
            found = mapping_[index(forearm)];
        }
        if (found < 0) {
            std::string list;
            for (const std::string& c : candidateNames(s)) {
                list += (list.empty() ? "" : ", ") + c;
            }
            throw FormatError("no joint for the " + std::string(toKey(s)) +
                              " segment; expected one named " + list + ".");
        }
        mapping_[index(s)] = found;
    }
    const Eigen::Matrix3d c = bvhToEarth();
    // Rest alignment per segment: our neutral axis onto the BVH bone in the rest pose.
    std::array<Eigen::Quaterniond, kSegmentCount> rest;
    const std::array<Segment, kSegmentCount> next = {
        Segment::Trunk,     Segment::Head,         Segment::Head,     Segment::RightLowerArm,
        Segment::RightHand, Segment::LeftLowerArm, Segment::LeftHand, Segment::RightCalf,
        Segment::RightFoot, Segment::RightFoot,    Segment::LeftCalf, Segment::LeftFoot,
        Segment::LeftFoot,  Segment::RightHand,    Segment::LeftHand};
    for (Segment s : kAllSegments) {
        const int joint = mapping_[index(s)];
        const auto p = model.parent(s);
        if (p && mapping_[index(*p)] == joint) {
            rest[index(s)] = rest[index(*p)]; // a hand put on its forearm's joint
            continue;
        }
        const int child = next[index(s)] == s ? -1 : mapping_[index(next[index(s)])];
        const bool hand = s == Segment::RightHand || s == Segment::LeftHand;
        Eigen::Vector3d bone = c * (hand ? handBone(bvh, joint) : boneVector(bvh, joint, child));
        if (s == Segment::Pelvis) {
            bone = Eigen::Vector3d::UnitZ(); // the hips' children spread sideways; keep it upright
        }
        rest[index(s)] =
            Eigen::Quaterniond::FromTwoVectors(model.axis(s).normalized(), bone.normalized());
    }

    // Converters often write a rest pose as frame 0 (CMU's has most channels 0): a jump to
    // frame 1 far larger than any later frame-to-frame change means it is not motion.
    std::size_t first = 0;
    if (bvh.frameCount() > 3) {
        auto largestChange = [&](std::size_t a, std::size_t b) {
            double change = 0.0;
            for (const BvhFile::Joint& j : bvh.joints()) {
                for (std::size_t k = 0; k < j.channels.size(); ++k) {
                    const auto ch = j.channels[k];
                    if (ch == BvhFile::Channel::Xrotation || ch == BvhFile::Channel::Yrotation ||
                        ch == BvhFile::Channel::Zrotation) {
                        change = std::max(change, std::abs(bvh.frame(a)[j.firstChannel + k] -
                                                           bvh.frame(b)[j.firstChannel + k]));
                    }
                }
            }
            return change;
        };
        const double jump = largestChange(0, 1);
        const double next = std::max(largestChange(1, 2), largestChange(2, 3));
        first = jump > 10.0 && jump > 5.0 * next ? 1 : 0;
    }
    skippedRestFrame_ = first == 1;

    const int hips = mapping_[index(Segment::Pelvis)];
    const double bvhLeg = chainLength(bvh, hips, mapping_[index(Segment::LeftFoot)]);
    const double ourLeg = model.lengths().leftThigh + model.lengths().leftCalf;
    const double scale = bvhLeg > 0.0 ? ourLeg / bvhLeg : 1.0;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (std::size_t f = first; f < bvh.frameCount(); ++f) {
        const auto global = bvh.globalTransforms(f);
        BodyPose pose;
        for (Segment s : kAllSegments) {
            const Eigen::Matrix3d g = global[static_cast<std::size_t>(mapping_[index(s)])].linear();
            pose[s] = (Eigen::Quaterniond(c * g * c.transpose()) * rest[index(s)]).normalized();
        }
        const Eigen::Vector3d hip =
            c * global[static_cast<std::size_t>(hips)].translation() * scale;
        if (f == first) {
            origin = Eigen::Vector3d(hip.x(), hip.y(), 0.0);
        }
        pose.root = hip - origin;
        // Keep quaternion signs continuous from frame to frame, for the spline.
        if (!frames_.empty()) {
            for (Segment s : kAllSegments) {
                if (frames_.back()[s].dot(pose[s]) < 0.0) {
                    pose[s].coeffs() = -pose[s].coeffs();
                }
            }
        }
        frames_.push_back(pose);
    }
    // Face +x at the first frame: forward is the pelvis's left axis turned right by 90 degrees
    // on the floor (defined even when the clip starts bent over or lying, unlike its own x).
    if (!frames_.empty()) {
        const Eigen::Vector3d left = frames_.front()[Segment::Pelvis] * Eigen::Vector3d::UnitY();
        const double yaw = std::atan2(-left.x(), left.y());
        facing_ = Eigen::Quaterniond(Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitZ()));
        for (BodyPose& pose : frames_) {
            for (Segment s : kAllSegments) {
                pose[s] = (facing_ * pose[s]).normalized();
            }
            pose.root = facing_ * pose.root;
        }
    }
    standing_.root = Eigen::Vector3d(0.0, 0.0, model.standingHipHeight());
    description_ = "motion capture " + name + " (" + std::to_string(frames_.size()) +
                   " frames at " + std::to_string(static_cast<int>(std::lround(1.0 / frameTime_))) +
                   " Hz)";
}

double BvhMotion::clipDuration() const
{
    return static_cast<double>(frames_.size() - 1) * frameTime_;
}

double BvhMotion::repetitionLength() const
{
    return 2.0 * kBlendS + kSettleS + clipDuration() + kHoldS + kRestS;
}

double BvhMotion::repetitionStart(int r) const
{
    return leadInS_ + r * repetitionLength();
}

double BvhMotion::duration() const
{
    return repetitionStart(repetitions_) - kRestS + kTailS;
}

std::vector<MotionPhase> BvhMotion::phases() const
{
    std::vector<MotionPhase> out = {{"still", 0.0, leadInS_}};
    for (int r = 0; r < repetitions_; ++r) {
        const double clipEnd = clipStart(r) + clipDuration();
        const double back = clipEnd + kHoldS;
        const double rest = back + kBlendS;
        out.push_back(
            {"into the clip's first pose", repetitionStart(r), repetitionStart(r) + kBlendS});
        out.push_back(
            {"still in the clip's first pose", repetitionStart(r) + kBlendS, clipStart(r)});
        out.push_back({"motion capture clip", clipStart(r), clipEnd});
        out.push_back({"hold the clip's last pose", clipEnd, back});
        out.push_back({"back to standing", back, rest});
        out.push_back({r + 1 == repetitions_ ? "still" : "rest", rest,
                       r + 1 == repetitions_ ? duration() : repetitionStart(r + 1)});
    }
    return out;
}

BodyPose BvhMotion::pose(double t) const
{
    if (t <= leadInS_) {
        return standing_;
    }
    const double cycles = std::clamp(std::floor((t - leadInS_) / repetitionLength()), 0.0,
                                     static_cast<double>(repetitions_ - 1));
    const int r = std::isfinite(cycles) ? static_cast<int>(cycles) : repetitions_ - 1;
    const double since = t - repetitionStart(r);
    auto blend = [&](const BodyPose& from, const BodyPose& to, double u) {
        BodyPose out;
        out.root = from.root + u * (to.root - from.root);
        for (Segment s : kAllSegments) {
            out[s] = from[s].slerp(u, to[s]).normalized();
        }
        return out;
    };
    if (since < kBlendS) {
        return blend(standing_, clipPose(0.0), minimumJerk(since / kBlendS));
    }
    const double clipTime = since - kBlendS - kSettleS;
    if (clipTime < clipDuration() + kHoldS) {
        return clipPose(clipTime);
    }
    const double back = clipTime - clipDuration() - kHoldS;
    return blend(clipPose(clipDuration()), standing_, minimumJerk(back / kBlendS));
}

BodyPose BvhMotion::clipPose(double clipTime) const
{
    if (frames_.size() == 1) {
        return frames_.front();
    }
    // After the clip the spline is held at its end, so the pose stays continuous.
    const auto last = static_cast<double>(frames_.size() - 1);
    const double x = std::clamp(clipTime / frameTime_, 0.0, std::nextafter(last, 0.0));
    const auto i = static_cast<std::size_t>(std::floor(x));
    const std::array<double, 4> w = bspline(x - static_cast<double>(i));
    const std::size_t idx[4] = {i == 0 ? 0 : i - 1, i, std::min(i + 1, frames_.size() - 1),
                                std::min(i + 2, frames_.size() - 1)};
    BodyPose out;
    out.root.setZero();
    for (int k = 0; k < 4; ++k) {
        out.root += w[static_cast<std::size_t>(k)] * frames_[idx[k]].root;
    }
    for (Segment s : kAllSegments) {
        // Spline in the tangent space at frame i.
        const Eigen::Quaterniond base = frames_[i][s];
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        for (int k = 0; k < 4; ++k) {
            v += w[static_cast<std::size_t>(k)] * logMap(base.conjugate() * frames_[idx[k]][s]);
        }
        out[s] = (base * expMap(v)).normalized();
    }
    return out;
}

} // namespace inertialab
