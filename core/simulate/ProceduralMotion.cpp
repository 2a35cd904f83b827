#include "core/simulate/ProceduralMotion.h"

#include "core/simulate/MinimumJerk.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <random>

namespace inertialab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMaxDelayS = 0.6; ///< the longest onset stagger, s

/// Walking speed of a minimum-jerk blend relative to its peak (30u^2(1-u)^2 / 1.875), in [0, 1].
double relativeSpeed(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    return 16.0 * u * u * (1.0 - u) * (1.0 - u);
}

void addGait(Posture& p, Gait gait, double phase, double amplitude)
{
    const double a = amplitude;
    const double sR = std::sin(phase);
    const double sL = std::sin(phase + kPi);
    const bool stairs = gait == Gait::Stairs;
    const double hip = stairs ? 0.45 : (gait == Gait::Turn ? 0.15 : 0.32);
    const double knee = stairs ? 0.55 : (gait == Gait::Turn ? 0.35 : 0.40);
    auto leg = [&](Dof hipFlex, Dof kneeFlex, Dof ankle, double s, double shifted) {
        p[hipFlex] += a * (hip * s + (stairs ? 0.35 : 0.05));
        // The knee folds most in swing, a quarter cycle after the hip moves forward.
        p[kneeFlex] += a * knee * (1.0 + std::sin(shifted)) * 0.5 + a * (stairs ? 0.3 : 0.08);
        p[ankle] += a * 0.12 * std::sin(shifted - 0.8);
    };
    leg(Dof::RHipFlex, Dof::RKneeFlex, Dof::RAnkleFlex, sR, phase + 1.2);
    leg(Dof::LHipFlex, Dof::LKneeFlex, Dof::LAnkleFlex, sL, phase + kPi + 1.2);
    if (gait != Gait::Turn) {
        // Arms swing against the legs.
        p[Dof::RShoulderFlex] += a * 0.28 * sL;
        p[Dof::LShoulderFlex] += a * 0.28 * sR;
        p[Dof::RElbowFlex] += a * (0.25 + 0.1 * sL);
        p[Dof::LElbowFlex] += a * (0.25 + 0.1 * sR);
        // The hands lag the swing a little at a loose wrist.
        p[Dof::RWristFlex] += a * 0.08 * std::sin(phase + kPi - 0.6);
        p[Dof::LWristFlex] += a * 0.08 * std::sin(phase - 0.6);
    }
    p[Dof::TrunkTwist] += a * 0.06 * sR;
    p[Dof::PelvisRoll] += a * 0.03 * std::sin(phase + 0.5 * kPi);
    p[Dof::TrunkFlex] += a * (stairs ? 0.15 : 0.04);
    // The hip centre bobs twice per stride, lowest at double support.
    p[Dof::RootZ] += a * 0.022 * (std::cos(2.0 * phase) - 1.0) * 0.5;
}

/// The postural adjustment's peak excursion per DOF, rad: a weight shift (pelvis, trunk, hips,
/// knees, ankles) with the head and arms following. Peak rates are a few to ~10 deg/s, so every
/// segment leaves rest when the movement starts, as in people, not only the prime movers.
/// `u(dof)`: the adjustment's progress for that DOF in [0, 1] (the segments' onsets may differ).
template <typename Progress> void addPosturalAdjustment(Posture& p, const Progress& u)
{
    constexpr double kDeg = kPi / 180.0;
    auto add = [&](Dof d, double peakDeg) {
        const double s = std::sin(kPi * std::clamp(u(d), 0.0, 1.0));
        p[d] += peakDeg * s * s * kDeg;
    };
    add(Dof::PelvisPitch, 5.0);
    add(Dof::PelvisRoll, 4.0);
    add(Dof::TrunkFlex, 2.0);
    add(Dof::TrunkLateral, -2.5);
    add(Dof::HeadFlex, 4.0);
    add(Dof::RShoulderFlex, 4.0);
    add(Dof::RShoulderAbd, 9.0);
    add(Dof::LShoulderFlex, 4.0);
    add(Dof::LShoulderAbd, 9.0);
    add(Dof::RElbowFlex, 8.0);
    add(Dof::LElbowFlex, 8.0);
    add(Dof::RWristFlex, 6.0);
    add(Dof::LWristFlex, 6.0);
    add(Dof::RHipFlex, 9.0);
    add(Dof::LHipFlex, 9.0);
    add(Dof::RKneeFlex, 12.0);
    add(Dof::LKneeFlex, 12.0);
    add(Dof::RAnkleFlex, 6.0);
    add(Dof::LAnkleFlex, 6.0);
}

/// The body group a DOF moves: 0 root and pelvis, 1 trunk, 2 head, 3 right arm, 4 left arm,
/// 5 right leg, 6 left leg.
std::size_t groupOf(std::size_t dof)
{
    switch (static_cast<Dof>(dof)) {
    case Dof::TrunkFlex:
    case Dof::TrunkLateral:
    case Dof::TrunkTwist: return 1;
    case Dof::HeadFlex: return 2;
    case Dof::RShoulderFlex:
    case Dof::RShoulderAbd:
    case Dof::RShoulderRot:
    case Dof::RElbowFlex:
    case Dof::RWristFlex: return 3;
    case Dof::LShoulderFlex:
    case Dof::LShoulderAbd:
    case Dof::LShoulderRot:
    case Dof::LElbowFlex:
    case Dof::LWristFlex: return 4;
    case Dof::RHipFlex:
    case Dof::RHipAbd:
    case Dof::RHipRot:
    case Dof::RKneeFlex:
    case Dof::RAnkleFlex: return 5;
    case Dof::LHipFlex:
    case Dof::LHipAbd:
    case Dof::LHipRot:
    case Dof::LKneeFlex:
    case Dof::LAnkleFlex: return 6;
    default: return 0;
    }
}

} // namespace

ProceduralMotion::ProceduralMotion(std::vector<Key> keys, std::string description, BodyModel model)
    : keys_(std::move(keys))
    , description_(std::move(description))
    , model_(std::move(model))
{
    assert(!keys_.empty());
}

double ProceduralMotion::duration() const
{
    return keys_.back().time;
}

Posture ProceduralMotion::posture(double t) const
{
    Posture p = blended(t);
    if (sway_) {
        sway_->addTo(p, t);
    }
    return p;
}

Posture ProceduralMotion::blended(double t) const
{
    if (t <= keys_.front().time) {
        return keys_.front().posture;
    }
    if (t >= keys_.back().time) {
        return keys_.back().posture;
    }
    const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                       [](double v, const Key& k) { return v < k.time; });
    const Key& b = *next;
    const Key& a = *(next - 1);
    const auto ka = static_cast<std::size_t>(next - 1 - keys_.begin());
    const double span = b.time - a.time;
    // Each DOF's progress through the blend, after its group's onset delay.
    auto progress = [&](std::size_t dof) {
        const double d = delayOf(ka, dof);
        return span > d ? std::clamp((t - a.time - d) / (span - d), 0.0, 1.0) : 1.0;
    };
    Posture p;
    for (std::size_t i = 0; i < kDofCount; ++i) {
        p.dof[i] =
            a.posture.dof[i] + (b.posture.dof[i] - a.posture.dof[i]) * minimumJerk(progress(i));
    }
    const double u = progress(static_cast<std::size_t>(Dof::RootX)); // the gait follows the root
    const double s = minimumJerk(u);
    if (a.gaitToNext != Gait::None) {
        double cycles = 0.0;
        if (a.gaitToNext == Gait::Turn) {
            cycles = std::abs(b.posture[Dof::Heading] - a.posture[Dof::Heading]) / (0.5 * kPi);
        } else {
            const double dx = b.posture[Dof::RootX] - a.posture[Dof::RootX];
            const double dy = b.posture[Dof::RootY] - a.posture[Dof::RootY];
            const double stride = a.gaitToNext == Gait::Stairs ? 0.56 : 1.3;
            cycles = std::hypot(dx, dy) / stride;
        }
        // Whole strides, so the legs end where they started; amplitude follows speed smoothly.
        cycles = std::max(1.0, std::round(cycles));
        addGait(p, a.gaitToNext, 2.0 * kPi * cycles * s, minimumJerk(relativeSpeed(u)));
    }
    // The adjustment may outlast a short blend: look back to the last blend that left rest.
    for (auto k = next - 1;; --k) {
        if (k->fromRest) {
            const double since = t - k->time;
            const auto key = static_cast<std::size_t>(k - keys_.begin());
            addPosturalAdjustment(p, [&](Dof d) {
                return (since - delayOf(key, static_cast<std::size_t>(d))) / kPosturalAdjustmentS;
            });
            break;
        }
        if (k == keys_.begin() || t - k->time >= kPosturalAdjustmentS + kMaxDelayS) {
            break;
        }
    }
    return p;
}

void ProceduralMotion::setOnsetStagger(double maxS, std::uint64_t seed)
{
    onsetDelays_.assign(keys_.size(), {});
    if (!(maxS > 0.0)) {
        onsetDelays_.clear();
        return;
    }
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> delay(0.0, std::min(maxS, kMaxDelayS));
    for (std::size_t k = 0; k + 1 < keys_.size(); ++k) {
        if (!keys_[k].fromRest) {
            continue;
        }
        const double limit = 0.25 * (keys_[k + 1].time - keys_[k].time);
        auto& d = onsetDelays_[k];
        for (double& g : d) {
            g = delay(rng);
        }
        const double first = *std::min_element(d.begin(), d.end());
        for (double& g : d) {
            g = std::min(g - first, limit); // one group sets off on time
        }
    }
}

double ProceduralMotion::delayOf(std::size_t key, std::size_t dof) const
{
    return onsetDelays_.empty() ? 0.0 : onsetDelays_[key][groupOf(dof)];
}

BodyPose ProceduralMotion::pose(double t) const
{
    BodyPose pose = posture(t).toPose();
    // Nothing goes far below the floor at z = 0: where a blend would push points under it
    // (knees bending while the hips rise, say), the whole body is lifted, as a person pushes up.
    // Both the lowest point (a soft minimum) and the lift (a C2 ramp) are smooth, so the lift
    // adds no jolt to the accelerometers. Standing feet (at z = 0 and above) get no lift.
    constexpr double kSoftness = 0.01; // m
    constexpr double kRamp = 0.04;     // m, lift eases in over this depth
    const auto joints = model_.jointPositions(pose);
    double sum = 0.0;
    for (const BodyPoint& p : model_.points()) {
        sum += std::exp(-model_.pointPosition(pose, joints, p.segment, p.local).z() / kSoftness);
    }
    const double softLowest = -kSoftness * std::log(sum);
    const double slack = kSoftness * std::log(static_cast<double>(model_.points().size()));
    const double depth = -softLowest - slack;
    double lift = 0.0;
    if (depth >= kRamp) {
        lift = depth - 0.5 * kRamp;
    } else if (depth > 0.0) {
        lift = depth * depth * depth / (kRamp * kRamp) -
               depth * depth * depth * depth / (2.0 * kRamp * kRamp * kRamp);
    }
    pose.root.z() += lift;
    return pose;
}

std::vector<MotionPhase> ProceduralMotion::phases() const
{
    std::vector<MotionPhase> out;
    for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
        const Key& k = keys_[i];
        if (!out.empty() && out.back().label == k.labelToNext) {
            out.back().end = keys_[i + 1].time;
        } else {
            out.push_back({k.labelToNext, k.time, keys_[i + 1].time});
        }
    }
    return out;
}

MotionBuilder::MotionBuilder(const BodyModel& model, const Posture& start)
    : model_(model)
{
    keys_.push_back({0.0, start, Gait::None, {}});
}

MotionBuilder& MotionBuilder::hold(double seconds, const std::string& label)
{
    return moveTo(current(), seconds, label);
}

MotionBuilder& MotionBuilder::moveTo(const Posture& target, double seconds,
                                     const std::string& label, Gait gait)
{
    keys_.back().gaitToNext = gait;
    keys_.back().labelToNext = label;
    const bool moves = target.dof != current().dof;
    if (moves) {
        seconds *= tempo_;
    }
    const bool afterHold =
        keys_.size() == 1 || keys_[keys_.size() - 2].posture.dof == current().dof;
    keys_.back().fromRest = moves && seconds > 0.0 && afterHold;
    keys_.push_back({time() + seconds, target, Gait::None, {}});
    return *this;
}

MotionBuilder& MotionBuilder::moveInPlace(Posture target, double seconds, const std::string& label)
{
    const auto joints = model_.jointPositions(current().toPose());
    const Eigen::Vector3d ankles =
        0.5 * (joints[index(Segment::RightFoot)] + joints[index(Segment::LeftFoot)]);
    return moveTo(
        target.plantedAt(model_, ankles.x(), ankles.y(), ankles.z() - BodyModel::kAnkleHeight),
        seconds, label);
}

ProceduralMotion MotionBuilder::build(const std::string& description) const
{
    return {keys_, description, model_};
}

} // namespace inertialab
