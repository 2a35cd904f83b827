#include "core/simulate/AdlLibrary.h"

#include <cmath>
#include <numbers>
#include <random>
#include <set>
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
    return p;
}

Posture reachingForward()
{
    Posture p;
    p[Dof::RShoulderFlex] = 90 * kDeg;
    p[Dof::RElbowFlex] = 5 * kDeg;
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

/// A near-fall from standing (Maidan 2014; Handelzalts 2019: trunk angular velocity peaks of
/// 100-250 deg/s within a few hundred ms, a rapid recovery step, upright again within 1-2 s).
/// Forward (a trip): trunk and pelvis pitch forward, the arms fling forward and up, the right
/// foot steps ahead. Backward (a slip): the trunk tips back, the arms reach forward, the left
/// foot steps back. Then back to upright where the step ended, a still moment, and two slow
/// steps back to the start.
void nearFall(MotionBuilder& b, std::mt19937_64& rng)
{
    const BodyModel& m = b.model();
    const Posture stand = b.current();
    const double h = stand[Dof::Heading];
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const bool forward = unit(rng) < 0.65;
    const double pitchDeg = 25.0 + 15.0 * unit(rng); // trunk in the world, deg
    const double lossS = 0.30 + 0.15 * unit(rng);    // losing balance, s
    const double stepM = forward ? 0.35 + 0.2 * unit(rng) : -(0.25 + 0.1 * unit(rng));
    const double uprightS = 0.9 + 0.6 * unit(rng);

    Posture lost = stand;
    const double sign = forward ? 1.0 : -1.0;
    lost[Dof::PelvisPitch] = sign * 0.35 * pitchDeg * kDeg;
    lost[Dof::TrunkFlex] = sign * 0.65 * pitchDeg * kDeg;
    lost[Dof::HeadFlex] = -sign * 10 * kDeg;
    lost[Dof::RShoulderFlex] = lost[Dof::LShoulderFlex] = (forward ? 75 : 55) * kDeg;
    lost[Dof::RShoulderAbd] = lost[Dof::LShoulderAbd] = 20 * kDeg;
    lost[Dof::RElbowFlex] = lost[Dof::LElbowFlex] = 25 * kDeg;
    if (forward) {
        lost[Dof::RHipFlex] = 30 * kDeg; // the tripped foot comes through
        lost[Dof::RKneeFlex] = 45 * kDeg;
    } else {
        lost[Dof::LHipFlex] = -20 * kDeg;
        lost[Dof::LKneeFlex] = 20 * kDeg;
    }
    lost[Dof::RootX] = stand[Dof::RootX] + 0.25 * stepM * std::cos(h);
    lost[Dof::RootY] = stand[Dof::RootY] + 0.25 * stepM * std::sin(h);
    lost[Dof::RootZ] = stand[Dof::RootZ] - 0.04;
    b.moveTo(lost, lossS, "near-fall: loss of balance");

    Posture step = lost;
    step[Dof::RootX] = stand[Dof::RootX] + stepM * std::cos(h);
    step[Dof::RootY] = stand[Dof::RootY] + stepM * std::sin(h);
    step[Dof::PelvisPitch] *= 0.6;
    step[Dof::TrunkFlex] *= 0.7;
    if (forward) {
        step[Dof::RHipFlex] = 35 * kDeg;
        step[Dof::RKneeFlex] = 10 * kDeg;
        step[Dof::LHipFlex] = -15 * kDeg;
    } else {
        step[Dof::LHipFlex] = -25 * kDeg;
        step[Dof::LKneeFlex] = 5 * kDeg;
        step[Dof::RHipFlex] = 15 * kDeg;
    }
    b.moveTo(step, 0.35, "near-fall: recovery step");

    const Posture upright = Posture::standing(m, step[Dof::RootX], step[Dof::RootY], h)
                                .plantedAt(m, step[Dof::RootX], step[Dof::RootY], 0.0);
    b.moveTo(upright, uprightS, "near-fall: back to upright");
    b.hold(1.0, "stand still after the near-fall");
    b.moveTo(stand, 2.0, "step back to the start", Gait::Walk);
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

} // namespace

std::string AdlLibrary::name(int adl)
{
    static constexpr const char* kSequence =
        "the full sequence: stand, lie down, stand up, sit, tie shoes, stand up, walk, pick up, "
        "reach forward, reach upward, stool";
    static const char* const kNames[kCount] = {
        "lying to standing up",
        "standing to sitting",
        "sitting, then bending to tie the shoes",
        "walking forward, turning around, walking back",
        "bending to pick up a ball",
        "reaching forward with the right hand",
        "reaching upward with the right hand",
        "stepping on a stool, holding 5 s, stepping down",
        "climbing 11 stairs, turning, holding 5 s, stepping down and turning",
        kSequence};
    if (adl < 1 || adl > kCount) {
        throw std::out_of_range("ADL numbers are 1 to 10");
    }
    return kNames[adl - 1];
}

ProceduralMotion AdlLibrary::build(int adl, const BodyModel& m, double leadInS,
                                   const ManifestProtocol& protocol, const NearFallPlan& nearFalls)
{
    const std::string description = "ADL " + std::to_string(adl) + ": " + name(adl);
    const int reps = protocol.repetitions;
    const double rest = protocol.restBetweenS;
    const Posture stand = Posture::standing(m);

    if (nearFalls.count > 0 && (adl == 3 || adl == 10)) {
        throw std::invalid_argument(adl == 3 ? "ADL 3 rests seated; near-falls are simulated "
                                               "from standing (ADLs 1, 2 and 4-9)"
                                             : "ADL 10 has no rests between repetitions for "
                                               "near-falls; use ADLs 1, 2 or 4-9");
    }
    if (nearFalls.count > reps) {
        throw std::invalid_argument("at most one near-fall per repetition (" +
                                    std::to_string(reps) + ")");
    }
    // The repetitions whose rest starts with a near-fall: spread evenly.
    std::set<int> withNearFall;
    for (int k = 0; k < nearFalls.count; ++k) {
        withNearFall.insert(1 + static_cast<int>((k + 0.5) * reps / nearFalls.count));
    }
    std::mt19937_64 rng(nearFalls.seed);

    if (adl == 10) {
        MotionBuilder b(m, stand);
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
    b.hold(leadInS, "still");
    for (int r = 1; r <= reps; ++r) {
        switch (adl) {
        case 1:
            getUpFromLying(b);
            if (withNearFall.count(r) > 0) {
                nearFall(b, rng); // standing, before lying down again
            }
            b.hold(rest, "stand still");
            lieDown(b);
            break;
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
        if (adl != 1 && withNearFall.count(r) > 0) {
            nearFall(b, rng);
        }
        b.hold(r == reps ? 3.0 : rest, r == reps ? "still" : "rest");
    }
    return b.build(description);
}

} // namespace inertialab
