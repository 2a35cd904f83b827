#include "core/simulate/AdlLibrary.h"

#include "core/simulate/BalanceLoss.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

namespace inertialab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Postures, built from the standing one. Angles in degrees where people think in degrees.
Posture seated(const BodyModel& m)
{
    Posture p;
    p[Dof::RHipFlex] = p[Dof::LHipFlex] = 90 * kDeg;
    p[Dof::RKneeFlex] = p[Dof::LKneeFlex] = 90 * kDeg;
    p[Dof::TrunkFlex] = 5 * kDeg;
    p[Dof::RElbowFlex] = p[Dof::LElbowFlex] = 60 * kDeg;
    p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = 15 * kDeg;
    p[Dof::RWristFlex] = p[Dof::LWristFlex] = 10 * kDeg; // relaxed hands, a little flexed
    // Seated on a chair whose front edge is at the knees: feet under the knees.
    return p.plantedAt(m, 0.0, 0.0);
}

Posture risingFromChair(const BodyModel& m)
{
    Posture p;
    p[Dof::PelvisPitch] = 30 * kDeg;
    p[Dof::TrunkFlex] = 25 * kDeg;
    p[Dof::RHipFlex] = p[Dof::LHipFlex] = 115 * kDeg;
    p[Dof::RKneeFlex] = p[Dof::LKneeFlex] = 80 * kDeg;
    p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = 30 * kDeg;
    p[Dof::RElbowFlex] = p[Dof::LElbowFlex] = 30 * kDeg;
    return p.plantedAt(m, 0.0, 0.0);
}

Posture supine(const BodyModel& m)
{
    Posture p;
    p[Dof::PelvisPitch] = -90 * kDeg;
    p[Dof::RootX] = -0.1;
    p[Dof::RootZ] = 0.11; // hip centre above the mat, m
    p[Dof::RShoulderAbd] = p[Dof::LShoulderAbd] = 10 * kDeg;
    p[Dof::RAnkleFlex] = p[Dof::LAnkleFlex] = -30 * kDeg;
    (void)m;
    return p;
}

Posture longSitting()
{
    Posture p;
    p[Dof::RootX] = -0.1;
    p[Dof::RootZ] = 0.11;
    p[Dof::PelvisPitch] = -15 * kDeg;
    p[Dof::TrunkFlex] = 35 * kDeg;
    p[Dof::RHipFlex] = p[Dof::LHipFlex] = 75 * kDeg;
    p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = 40 * kDeg;
    p[Dof::RAnkleFlex] = p[Dof::LAnkleFlex] = -20 * kDeg;
    return p;
}

Posture crouch(const BodyModel& m)
{
    Posture p;
    p[Dof::PelvisPitch] = 35 * kDeg;
    p[Dof::TrunkFlex] = 25 * kDeg;
    p[Dof::RHipFlex] = p[Dof::LHipFlex] = 125 * kDeg;
    p[Dof::RKneeFlex] = p[Dof::LKneeFlex] = 125 * kDeg;
    p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = 45 * kDeg;
    return p.plantedAt(m, 0.25, 0.0);
}

Posture tyingShoes(const Posture& sit)
{
    Posture p = sit;
    p[Dof::TrunkFlex] = 65 * kDeg;
    p[Dof::PelvisPitch] = 15 * kDeg;
    p[Dof::HeadFlex] = 20 * kDeg;
    p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = 55 * kDeg;
    p[Dof::RElbowFlex] = p[Dof::LElbowFlex] = 35 * kDeg;
    p[Dof::RShoulderAbd] = p[Dof::LShoulderAbd] = 8 * kDeg;
    p[Dof::RWristFlex] = p[Dof::LWristFlex] = 25 * kDeg;
    return p;
}

Posture pickingUp()
{
    Posture p;
    p[Dof::PelvisPitch] = 45 * kDeg;
    p[Dof::TrunkFlex] = 40 * kDeg;
    p[Dof::HeadFlex] = 15 * kDeg;
    p[Dof::RHipFlex] = p[Dof::LHipFlex] = 85 * kDeg;
    p[Dof::RKneeFlex] = p[Dof::LKneeFlex] = 55 * kDeg;
    p[Dof::RAnkleFlex] = p[Dof::LAnkleFlex] = 15 * kDeg;
    p[Dof::RShoulderFlex] = 80 * kDeg;
    p[Dof::RElbowFlex] = 10 * kDeg;
    p[Dof::LShoulderFlex] = 30 * kDeg;
    p[Dof::LElbowFlex] = 30 * kDeg;
    p[Dof::RWristFlex] = 15 * kDeg; // fingers round the ball
    return p;
}

Posture reachingForward()
{
    Posture p;
    p[Dof::RShoulderFlex] = 90 * kDeg;
    p[Dof::RElbowFlex] = 5 * kDeg;
    p[Dof::RWristFlex] = -15 * kDeg; // the hand opens to the shelf
    p[Dof::TrunkFlex] = 12 * kDeg;
    p[Dof::TrunkTwist] = -8 * kDeg;
    return p;
}

Posture reachingUp()
{
    Posture p;
    p[Dof::RShoulderFlex] = 165 * kDeg;
    p[Dof::RShoulderAbd] = 10 * kDeg;
    p[Dof::RElbowFlex] = 5 * kDeg;
    p[Dof::RWristFlex] = -20 * kDeg;
    p[Dof::TrunkLateral] = -4 * kDeg;
    p[Dof::TrunkFlex] = -4 * kDeg;
    p[Dof::RAnkleFlex] = p[Dof::LAnkleFlex] = -8 * kDeg; // on the toes a little
    return p;
}

// --- activities: each function appends one repetition, starting and ending in its rest pose ---

void getUpFromLying(MotionBuilder& b)
{
    const BodyModel& m = b.model();
    b.moveTo(longSitting(), 2.2, "sit up");
    b.moveTo(crouch(m), 2.4, "draw the knees up and rise onto the feet");
    b.moveTo(Posture::standing(m, 0.25), 2.2, "stand up");
}

void lieDown(MotionBuilder& b)
{
    const BodyModel& m = b.model();
    b.moveTo(crouch(m), 2.0, "crouch");
    b.moveTo(longSitting(), 2.4, "sit down on the mat");
    b.moveTo(supine(m), 2.0, "lie back");
}

void sitDown(MotionBuilder& b)
{
    const BodyModel& m = b.model();
    b.moveTo(risingFromChair(m), 1.3, "sit down");
    b.moveTo(seated(m), 1.0, "sit down");
}

void standUpFromChair(MotionBuilder& b)
{
    const BodyModel& m = b.model();
    b.moveTo(risingFromChair(m), 1.0, "stand up");
    b.moveTo(Posture::standing(m), 1.3, "stand up");
}

void tieShoes(MotionBuilder& b)
{
    const Posture sit = b.current();
    Posture down = tyingShoes(sit);
    b.moveTo(down, 1.6, "bend to the shoes");
    // Hands working at the laces: small alternating elbow movements.
    for (int i = 0; i < 3; ++i) {
        Posture a = down;
        a[Dof::RElbowFlex] += 15 * kDeg;
        a[Dof::LElbowFlex] -= 10 * kDeg;
        a[Dof::RWristFlex] -= 20 * kDeg;
        a[Dof::LWristFlex] += 15 * kDeg;
        b.moveTo(a, 0.5, "tie the shoes");
        b.moveTo(down, 0.5, "tie the shoes");
    }
    b.moveTo(sit, 1.6, "sit up");
}

void walkTurnBack(MotionBuilder& b, double distance)
{
    const BodyModel& m = b.model();
    const Posture start = b.current();
    const double x0 = start[Dof::RootX];
    const double h0 = start[Dof::Heading];
    Posture far = start;
    far[Dof::RootX] = x0 + distance * std::cos(h0);
    far[Dof::RootY] = start[Dof::RootY] + distance * std::sin(h0);
    b.moveTo(far, distance / 0.85, "walk forward", Gait::Walk);
    Posture turned = far;
    turned[Dof::Heading] = h0 + kPi;
    b.moveTo(turned, 2.4, "turn around", Gait::Turn);
    Posture back = start;
    back[Dof::Heading] = h0 + kPi;
    b.moveTo(back, distance / 0.85, "walk back", Gait::Walk);
    Posture again = start;
    again[Dof::Heading] = h0 + 2 * kPi;
    b.moveTo(again, 2.4, "turn to the start direction", Gait::Turn);
    // Heading 2 pi equals 0: restate it so later blends do not spin back.
    (void)m;
}

void pickUpBall(MotionBuilder& b)
{
    const Posture stand = b.current();
    b.moveInPlace(pickingUp(), 1.8, "bend to the ball");
    b.hold(0.8, "grasp the ball");
    b.moveInPlace(stand, 1.8, "straighten up");
}

void reachWith(MotionBuilder& b, const Posture& target, const std::string& what)
{
    const Posture stand = b.current();
    Posture t = target;
    t[Dof::Heading] = stand[Dof::Heading];
    b.moveInPlace(t, 1.3, "reach " + what);
    b.hold(1.5, "hold the reach");
    b.moveInPlace(stand, 1.3, "lower the arm");
}

void stepOnStool(MotionBuilder& b)
{
    const BodyModel& m = b.model();
    const Posture stand = b.current();
    const double x0 = stand[Dof::RootX];
    constexpr double kStoolHeight = 0.25; // m
    constexpr double kStoolAhead = 0.35;  // m, stool centre ahead of the feet
    Posture lift = stand;
    lift[Dof::RHipFlex] = 65 * kDeg;
    lift[Dof::RKneeFlex] = 95 * kDeg;
    lift[Dof::RAnkleFlex] = 10 * kDeg;
    lift[Dof::TrunkFlex] = 10 * kDeg;
    lift[Dof::PelvisPitch] = 5 * kDeg;
    b.moveTo(lift, 0.9, "lift the right foot");
    Posture rise = stand;
    rise[Dof::LHipFlex] = -15 * kDeg;
    rise[Dof::LKneeFlex] = 35 * kDeg;
    rise[Dof::LAnkleFlex] = -20 * kDeg;
    rise[Dof::TrunkFlex] = 12 * kDeg;
    rise[Dof::RootX] = x0 + 0.75 * kStoolAhead;
    rise[Dof::RootZ] = stand[Dof::RootZ] + 0.8 * kStoolHeight;
    b.moveTo(rise, 1.2, "step up");
    const Posture onStool =
        Posture::standing(m, x0 + kStoolAhead, stand[Dof::RootY], stand[Dof::Heading])
            .plantedAt(m, x0 + kStoolAhead, stand[Dof::RootY], kStoolHeight);
    b.moveTo(onStool, 1.0, "bring the left foot up");
    b.hold(5.0, "stand on the stool");
    Posture lower = onStool;
    lower[Dof::LHipFlex] = -20 * kDeg;
    lower[Dof::LKneeFlex] = 25 * kDeg;
    lower[Dof::RKneeFlex] = 30 * kDeg;
    lower[Dof::RHipFlex] = 20 * kDeg;
    lower[Dof::RootX] = x0 + 0.4 * kStoolAhead;
    lower[Dof::RootZ] = onStool[Dof::RootZ] - 0.45 * kStoolHeight;
    b.moveTo(lower, 1.1, "step down");
    b.moveTo(stand, 1.1, "bring the right foot down");
}

void climbStairs(MotionBuilder& b)
{
    const BodyModel& m = b.model();
    constexpr int kSteps = 11;
    constexpr double kRise = 0.17;  // m per step
    constexpr double kGoing = 0.28; // m per step
    const Posture bottom = b.current();
    const double h0 = bottom[Dof::Heading];
    Posture top = bottom;
    top[Dof::RootX] += kSteps * kGoing * std::cos(h0);
    top[Dof::RootY] += kSteps * kGoing * std::sin(h0);
    top[Dof::RootZ] += kSteps * kRise;
    b.moveTo(top, kSteps * 0.62, "climb the stairs", Gait::Stairs);
    Posture turned = top;
    turned[Dof::Heading] = h0 + kPi;
    b.moveTo(turned, 2.4, "turn on the landing", Gait::Turn);
    b.hold(5.0, "hold on the landing");
    Posture down = bottom;
    down[Dof::Heading] = h0 + kPi;
    b.moveTo(down, kSteps * 0.68, "step down the stairs", Gait::Stairs);
    Posture again = bottom;
    again[Dof::Heading] = h0 + 2 * kPi;
    b.moveTo(again, 2.4, "turn around", Gait::Turn);
    (void)m;
}

/// Normalises the heading of the current key to (-pi, pi] without moving: the last key of a
/// turn may sit at 2 pi, and the next blend must start from the equivalent angle.
void wrapHeading(MotionBuilder& b)
{
    Posture p = b.current();
    const double h = std::remainder(p[Dof::Heading], 2 * kPi);
    if (h != p[Dof::Heading]) {
        p[Dof::Heading] = h;
        b.moveTo(p, 0.0, "rest");
    }
}

/// One repetition of ADL 2-9, from its rest pose back to it.
void appendRepetition(MotionBuilder& b, int adl)
{
    switch (adl) {
    case 2:
        sitDown(b);
        b.hold(2.0, "sit still");
        standUpFromChair(b);
        break;
    case 3: tieShoes(b); break;
    case 4:
        walkTurnBack(b, 4.0);
        wrapHeading(b);
        break;
    case 5: pickUpBall(b); break;
    case 6: reachWith(b, reachingForward(), "forward"); break;
    case 7: reachWith(b, reachingUp(), "upward"); break;
    case 8: stepOnStool(b); break;
    case 9:
        climbStairs(b);
        wrapHeading(b);
        break;
    default: throw std::out_of_range("ADL numbers are 1 to 10");
    }
}

} // namespace

ProceduralMotion AdlLibrary::build(int adl, const BodyModel& m, double leadInS,
                                   const ManifestProtocol& protocol, const NearFallPlan& nearFalls,
                                   Tempo tempo)
{
    const std::string description = "ADL " + std::to_string(adl) + ": " + AdlProtocol::name(adl);
    const int reps = protocol.repetitions;
    const double rest = protocol.restBetweenS;
    const Posture stand = Posture::standing(m);

    const int events = nearFalls.count + nearFalls.falls;
    if (events > 0 && (adl == 3 || adl == 10)) {
        throw std::invalid_argument(adl == 3 ? "ADL 3 rests seated; near-falls and falls are "
                                               "simulated from standing (ADLs 1, 2 and 4-9)"
                                             : "ADL 10 has no rests between repetitions for "
                                               "near-falls or falls; use ADLs 1, 2 or 4-9");
    }
    if (events > reps) {
        throw std::invalid_argument("at most one near-fall or fall per repetition (" +
                                    std::to_string(reps) + ")");
    }
    // The repetitions whose rest starts with an event: spread evenly; which of them are falls,
    // and every event's kind, drawn from the seed.
    std::mt19937_64 rng(nearFalls.seed);
    std::vector<bool> isFall(static_cast<std::size_t>(events), false);
    std::fill(isFall.begin(), isFall.begin() + nearFalls.falls, true);
    std::shuffle(isFall.begin(), isFall.end(), rng);
    std::map<int, bool> eventAt; // repetition -> a fall?
    for (int k = 0; k < events; ++k) {
        eventAt[1 + static_cast<int>((k + 0.5) * reps / events)] =
            isFall[static_cast<std::size_t>(k)];
    }
    auto balanceLoss = [&](MotionBuilder& b, int r) {
        const auto it = eventAt.find(r);
        if (it == eventAt.end()) {
            return;
        }
        const BalanceLossKind kind =
            kAllBalanceLossKinds[std::uniform_int_distribution<std::size_t>(
                0, kAllBalanceLossKinds.size() - 1)(rng)];
        const Posture before = b.current();
        // Standing, at the start of the rest: a moment after the repetition ends.
        b.hold(std::uniform_real_distribution<double>(0.3, 0.8)(rng), "rest");
        if (it->second) {
            BalanceLoss::appendFall(b, kind, 3.0, rng);
            BalanceLoss::appendGetUp(b, before[Dof::Heading]);
        } else {
            BalanceLoss::appendNearFall(b, kind, rng);
            b.hold(1.0, "stand still after the near-fall");
        }
        b.moveTo(before, 2.0, "step back to the start", Gait::Walk);
    };

    if (adl == 10) {
        MotionBuilder b(m, stand);
        b.setTempo(tempo.tempo);
        b.hold(leadInS, "still");
        lieDown(b);
        b.hold(3.0, "lie still");
        getUpFromLying(b);
        b.moveTo(Posture::standing(m), 1.2, "step back", Gait::Walk);
        b.hold(3.0, "stand still");
        sitDown(b);
        b.hold(2.0, "sit still");
        tieShoes(b);
        b.hold(2.0, "sit still");
        standUpFromChair(b);
        b.hold(3.0, "stand still");
        walkTurnBack(b, 4.0);
        wrapHeading(b);
        b.hold(3.0, "stand still");
        pickUpBall(b);
        b.hold(3.0, "stand still");
        reachWith(b, reachingForward(), "forward");
        b.hold(3.0, "stand still");
        reachWith(b, reachingUp(), "upward");
        b.hold(3.0, "stand still");
        stepOnStool(b);
        b.hold(3.0, "still");
        return b.build(description);
    }

    // The pose each repetition starts from and returns to.
    Posture restPose = stand;
    if (adl == 1) {
        restPose = supine(m);
    } else if (adl == 3) {
        restPose = seated(m);
    }
    MotionBuilder b(m, restPose);
    b.setTempo(tempo.tempo);
    b.hold(leadInS, "still");
    for (int r = 1; r <= reps; ++r) {
        switch (adl) {
        case 1:
            getUpFromLying(b);
            balanceLoss(b, r); // standing, before lying down again
            b.hold(rest, "stand still");
            lieDown(b);
            break;
        default: appendRepetition(b, adl); break;
        }
        if (adl != 1) {
            balanceLoss(b, r);
        }
        b.hold(r == reps ? 3.0 : rest, r == reps ? "still" : "rest");
    }
    return b.build(description);
}

} // namespace inertialab

namespace inertialab {

ProceduralMotion AdlLibrary::buildTrial(const TrialPlan& plan, const BodyModel& m, double leadInS,
                                        Tempo tempo)
{
    if (plan.adl < 0 || plan.adl > 9) {
        throw std::out_of_range("trials hold ADLs 1 to 9, or 0 for standing quietly");
    }
    std::mt19937_64 rng(plan.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double total = 15.0 + 5.0 * unit(rng) + leadInS - 1.0; // s, the trial's length
    const Posture stand = Posture::standing(m);
    std::string description;
    Posture start = stand;
    if (plan.event == TrialEvent::None && plan.adl == 1) {
        start = supine(m);
    } else if (plan.event == TrialEvent::None && plan.adl == 3) {
        start = seated(m);
    }
    MotionBuilder b(m, start);
    b.setTempo(tempo.tempo);
    b.hold(leadInS, "still");
    if (plan.event == TrialEvent::None) {
        if (plan.adl == 0) {
            description = "standing quietly";
        } else {
            description = "ADL " + std::to_string(plan.adl) + ": " + AdlProtocol::name(plan.adl);
            if (plan.adl == 1) {
                getUpFromLying(b);
            } else {
                appendRepetition(b, plan.adl);
            }
        }
    } else {
        const BalanceLossKind kind =
            plan.kind ? *plan.kind
                      : kAllBalanceLossKinds[std::uniform_int_distribution<std::size_t>(
                            0, kAllBalanceLossKinds.size() - 1)(rng)];
        const bool fall = plan.event == TrialEvent::Fall;
        description =
            std::string(fall ? "a fall" : "a near-fall") + " (" + std::string(toKey(kind)) + ")";
        // Trips, slips and missteps happen while walking; a sideways loss half the time.
        const double coin = unit(rng);
        if (plan.walking.value_or(kind != BalanceLossKind::Lateral || coin < 0.5)) {
            const double metres = 1.5 + 1.5 * unit(rng);
            Posture ahead = stand;
            ahead[Dof::RootX] += metres;
            b.moveTo(ahead, metres / 0.85, "walk forward", Gait::Walk);
        } else {
            b.hold(0.5 + 1.5 * unit(rng), "stand still");
        }
        if (fall) {
            BalanceLoss::appendFall(b, kind, 1.0, rng);
        } else {
            BalanceLoss::appendNearFall(b, kind, rng);
            if (unit(rng) < 0.5) {
                b.hold(1.0, "stand still after the near-fall");
                Posture on = b.current();
                on[Dof::RootX] += 1.5;
                b.moveTo(on, 1.5 / 0.85, "walk on", Gait::Walk);
            }
        }
    }
    if (b.time() < total) {
        const bool lying = plan.event == TrialEvent::Fall;
        b.hold(total - b.time(), lying ? "lying after the fall" : "still");
    }
    return b.build("trial: " + description);
}

} // namespace inertialab
