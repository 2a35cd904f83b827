#include "core/simulate/BalanceLoss.h"

#include <cmath>
#include <numbers>

namespace inertialab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

/// A uniform draw in [lo, hi].
double draw(std::mt19937_64& rng, double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// The posture moved by `forward` m along the heading and `left` m to its left.
Posture shifted(Posture p, double heading, double forward, double left)
{
    p[Dof::RootX] += forward * std::cos(heading) - left * std::sin(heading);
    p[Dof::RootY] += forward * std::sin(heading) + left * std::cos(heading);
    return p;
}

std::string label(const char* prefix, BalanceLossKind kind, const std::string& what)
{
    return std::string(prefix) + ": " + std::string(toKey(kind)) + ": " + what;
}

/// Where balance is lost to, and how fast. Angles in the world are shared between the pelvis
/// and the trunk as people share them (a third at the pelvis). `scale` > 1 for a fall, whose
/// first moments are the same but larger. The sizes follow the perturbation studies:
/// trunk angular velocity of 100-250 deg/s within 0.2-0.4 s (trips: Pijnappels 2005,
/// Handelzalts 2019; slips: Bhatt 2006, trunk backward 10-30 deg, pelvis drop 5-10 cm).
struct Lost {
    Posture posture;
    double seconds = 0.3;
    double side = 1.0; ///< +1: to the right (-y), -1: to the left
};

Lost lossOfBalance(const Posture& stand, BalanceLossKind kind, double scale, std::mt19937_64& rng)
{
    const double h = stand[Dof::Heading];
    Lost l;
    l.side = draw(rng, 0.0, 1.0) < 0.5 ? 1.0 : -1.0;
    Posture p = stand;
    switch (kind) {
    case BalanceLossKind::Trip: {
        const double pitch = scale * draw(rng, 25.0, 45.0);
        p[Dof::PelvisPitch] = 0.35 * pitch * kDeg;
        p[Dof::TrunkFlex] = 0.65 * pitch * kDeg;
        p[Dof::HeadFlex] = -10 * kDeg;
        p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = draw(rng, 60.0, 90.0) * kDeg;
        p[Dof::RShoulderAbd] = p[Dof::LShoulderAbd] = 20 * kDeg;
        p[Dof::RElbowFlex] = p[Dof::LElbowFlex] = 25 * kDeg;
        p[Dof::RHipFlex] = 30 * kDeg; // the tripped foot is held back, then comes through
        p[Dof::RKneeFlex] = 45 * kDeg;
        p = shifted(p, h, 0.12 * scale, 0.0);
        p[Dof::RootZ] -= 0.04;
        l.seconds = draw(rng, 0.25, 0.40);
        break;
    }
    case BalanceLossKind::Slip: {
        const double back = scale * draw(rng, 15.0, 30.0);
        p[Dof::PelvisPitch] = -0.4 * back * kDeg;
        p[Dof::TrunkFlex] = -0.6 * back * kDeg;
        p[Dof::HeadFlex] = 12 * kDeg;
        p[Dof::RHipFlex] = draw(rng, 30.0, 45.0) * kDeg; // the stance foot slides ahead
        p[Dof::RKneeFlex] = 5 * kDeg;
        p[Dof::LHipFlex] = 15 * kDeg;
        p[Dof::LKneeFlex] = draw(rng, 25.0, 35.0) * kDeg; // the other leg gives
        p[Dof::RShoulderAbd] = p[Dof::LShoulderAbd] = draw(rng, 50.0, 80.0) * kDeg;
        p[Dof::RShoulderFlex] = p[Dof::LShoulderFlex] = draw(rng, 30.0, 50.0) * kDeg;
        p = shifted(p, h, -0.08 * scale, 0.0);
        p[Dof::RootZ] -= draw(rng, 0.05, 0.09) * scale;
        l.seconds = draw(rng, 0.22, 0.35);
        break;
    }
    case BalanceLossKind::Misstep: {
        p[Dof::RKneeFlex] = scale * draw(rng, 30.0, 45.0) * kDeg; // the knee gives way
        p[Dof::RHipFlex] = 20 * kDeg;
        p[Dof::RAnkleFlex] = -10 * kDeg;
        p[Dof::PelvisRoll] = l.side * scale * draw(rng, 6.0, 12.0) * kDeg;
        p[Dof::PelvisPitch] = scale * draw(rng, 8.0, 14.0) * kDeg;
        p[Dof::TrunkFlex] = scale * draw(rng, 10.0, 20.0) * kDeg;
        p[Dof::TrunkLateral] = l.side * scale * draw(rng, 8.0, 15.0) * kDeg;
        p[Dof::RShoulderAbd] = p[Dof::LShoulderAbd] = draw(rng, 30.0, 60.0) * kDeg;
        p = shifted(p, h, 0.05, -0.05 * l.side);
        p[Dof::RootZ] -= draw(rng, 0.06, 0.10) * scale;
        l.seconds = draw(rng, 0.20, 0.35);
        break;
    }
    case BalanceLossKind::Lateral: {
        p[Dof::PelvisRoll] = l.side * scale * draw(rng, 8.0, 15.0) * kDeg;
        p[Dof::TrunkLateral] = l.side * scale * draw(rng, 12.0, 25.0) * kDeg;
        p[Dof::TrunkFlex] = draw(rng, 0.0, 10.0) * kDeg;
        const double arm = draw(rng, 40.0, 80.0) * kDeg;
        p[Dof::RShoulderAbd] = l.side > 0 ? arm : 0.5 * arm; // the arm on the falling side
        p[Dof::LShoulderAbd] = l.side > 0 ? 0.5 * arm : arm;
        p[l.side > 0 ? Dof::LHipAbd : Dof::RHipAbd] = draw(rng, 10.0, 20.0) * kDeg;
        p = shifted(p, h, 0.0, -0.08 * l.side * scale);
        p[Dof::RootZ] -= 0.03;
        l.seconds = draw(rng, 0.25, 0.40);
        break;
    }
    }
    l.posture = p;
    return l;
}

} // namespace

std::string_view toKey(BalanceLossKind kind)
{
    switch (kind) {
    case BalanceLossKind::Trip: return "trip";
    case BalanceLossKind::Slip: return "slip";
    case BalanceLossKind::Misstep: return "misstep";
    case BalanceLossKind::Lateral: return "lateral";
    }
    return "trip";
}

namespace {
/// Reactions keep their own timing, whatever the person's tempo for voluntary movement.
class OwnTempo {
public:
    explicit OwnTempo(MotionBuilder& b)
        : b_(b)
        , tempo_(b.tempo())
    {
        b.setTempo(1.0);
    }
    ~OwnTempo() { b_.setTempo(tempo_); }
    OwnTempo(const OwnTempo&) = delete;
    OwnTempo& operator=(const OwnTempo&) = delete;

private:
    MotionBuilder& b_;
    double tempo_;
};
} // namespace

void BalanceLoss::appendNearFall(MotionBuilder& b, BalanceLossKind kind, std::mt19937_64& rng)
{
    const OwnTempo own(b);
    const BodyModel& m = b.model();
    const Posture stand = b.current();
    const double h = stand[Dof::Heading];
    const Lost lost = lossOfBalance(stand, kind, 1.0, rng);
    b.moveTo(lost.posture, lost.seconds, label(kNearFallPrefix, kind, "loss of balance"));

    // The compensatory step (300-500 ms: Maki & McIlroy 1997) where the body is falling to, the
    // trunk pulled back half-way; a second, shorter step in a third of the trips and slips.
    double forward = 0.0;
    double left = 0.0;
    Posture step = lost.posture;
    switch (kind) {
    case BalanceLossKind::Trip:
        forward = draw(rng, 0.35, 0.60);
        step[Dof::RHipFlex] = 35 * kDeg;
        step[Dof::RKneeFlex] = 10 * kDeg;
        step[Dof::LHipFlex] = -15 * kDeg;
        break;
    case BalanceLossKind::Slip:
        forward = -draw(rng, 0.15, 0.30);
        step[Dof::RHipFlex] = 10 * kDeg; // the slipping foot is pulled back under the body
        step[Dof::LHipFlex] = -20 * kDeg;
        step[Dof::LKneeFlex] = 15 * kDeg;
        step[Dof::TrunkFlex] = 15 * kDeg; // the trunk is thrown forward against the fall
        break;
    case BalanceLossKind::Misstep:
        forward = draw(rng, 0.15, 0.30);
        left = -lost.side * draw(rng, 0.10, 0.25);
        step[Dof::RKneeFlex] = 15 * kDeg;
        step[Dof::LHipFlex] = 25 * kDeg;
        step[Dof::LKneeFlex] = 20 * kDeg;
        break;
    case BalanceLossKind::Lateral:
        left = -lost.side * draw(rng, 0.25, 0.45);
        step[Dof::RHipAbd] = step[Dof::LHipAbd] = 0.0;
        step[lost.side > 0 ? Dof::RHipAbd : Dof::LHipAbd] = 15 * kDeg;
        break;
    }
    step[Dof::PelvisPitch] *= 0.6;
    step[Dof::PelvisRoll] *= 0.5;
    step[Dof::TrunkLateral] *= 0.5;
    if (kind != BalanceLossKind::Slip) {
        step[Dof::TrunkFlex] *= 0.7;
    }
    step[Dof::RootX] = stand[Dof::RootX];
    step[Dof::RootY] = stand[Dof::RootY];
    step = shifted(step, h, forward, left);
    b.moveTo(step, draw(rng, 0.30, 0.45), label(kNearFallPrefix, kind, "recovery step"));
    double x = step[Dof::RootX];
    double y = step[Dof::RootY];
    if (kind != BalanceLossKind::Lateral && draw(rng, 0.0, 1.0) < 0.35) {
        Posture second = step;
        second[Dof::TrunkFlex] *= 0.6;
        second[Dof::PelvisPitch] *= 0.6;
        std::swap(second[Dof::RHipFlex], second[Dof::LHipFlex]);
        second = shifted(second, h, 0.5 * forward, 0.0);
        b.moveTo(second, draw(rng, 0.25, 0.35), label(kNearFallPrefix, kind, "recovery step"));
        x = second[Dof::RootX];
        y = second[Dof::RootY];
    }
    const Posture upright = Posture::standing(m, x, y, h).plantedAt(m, x, y, 0.0);
    b.moveTo(upright, draw(rng, 0.8, 1.5), label(kNearFallPrefix, kind, "back to upright"));
}

void BalanceLoss::appendFall(MotionBuilder& b, BalanceLossKind kind, double lyingS,
                             std::mt19937_64& rng)
{
    const OwnTempo own(b);
    const Posture stand = b.current();
    const double h = stand[Dof::Heading];
    const Lost lost = lossOfBalance(stand, kind, 1.2, rng);
    b.moveTo(lost.posture, lost.seconds, label(kFallPrefix, kind, "loss of balance"));

    // Down to the floor in 0.4-0.7 s from the loss of balance (falls from standing reach the
    // floor 0.5-0.8 s after they begin: Hsiao & Robinovitch 1998), arms out to break it.
    Posture down;
    down[Dof::Heading] = h;
    down[Dof::RootZ] = 0.12; // hip centre above the floor, m; the floor lifts the rest
    double forward = 0.0;
    double left = 0.0;
    switch (kind) {
    case BalanceLossKind::Trip:
    case BalanceLossKind::Misstep:
        down[Dof::PelvisPitch] = 85 * kDeg; // prone
        down[Dof::RShoulderFlex] = down[Dof::LShoulderFlex] = 120 * kDeg;
        down[Dof::RElbowFlex] = down[Dof::LElbowFlex] = 40 * kDeg;
        down[Dof::RKneeFlex] = down[Dof::LKneeFlex] = 20 * kDeg;
        forward = draw(rng, 0.8, 1.0);
        break;
    case BalanceLossKind::Slip:
        down[Dof::PelvisPitch] = -88 * kDeg; // on the back
        down[Dof::RShoulderAbd] = down[Dof::LShoulderAbd] = 45 * kDeg;
        down[Dof::RHipFlex] = down[Dof::LHipFlex] = 20 * kDeg;
        down[Dof::RKneeFlex] = down[Dof::LKneeFlex] = 30 * kDeg;
        forward = -draw(rng, 0.5, 0.7);
        break;
    case BalanceLossKind::Lateral:
        down[Dof::PelvisRoll] = lost.side * 85 * kDeg; // on the side
        down[lost.side > 0 ? Dof::RShoulderAbd : Dof::LShoulderAbd] = 100 * kDeg;
        down[Dof::RHipFlex] = down[Dof::LHipFlex] = 25 * kDeg;
        down[Dof::RKneeFlex] = down[Dof::LKneeFlex] = 35 * kDeg;
        left = -lost.side * draw(rng, 0.6, 0.8);
        break;
    }
    down[Dof::RootX] = stand[Dof::RootX];
    down[Dof::RootY] = stand[Dof::RootY];
    down = shifted(down, h, forward, left);
    b.moveTo(down, draw(rng, 0.40, 0.65), label(kFallPrefix, kind, "descent to the floor"));
    b.hold(lyingS, "lying after the fall");
}

void BalanceLoss::appendGetUp(MotionBuilder& b, double heading)
{
    const BodyModel& m = b.model();
    const Posture lying = b.current();
    const double x = lying[Dof::RootX];
    const double y = lying[Dof::RootY];
    Posture back;
    back[Dof::Heading] = heading;
    back[Dof::PelvisPitch] = -90 * kDeg;
    back[Dof::RootX] = x;
    back[Dof::RootY] = y;
    back[Dof::RootZ] = 0.11;
    b.moveTo(back, 2.0, "roll onto the back");
    Posture sit = back;
    sit[Dof::PelvisPitch] = -15 * kDeg;
    sit[Dof::TrunkFlex] = 35 * kDeg;
    sit[Dof::RHipFlex] = sit[Dof::LHipFlex] = 75 * kDeg;
    sit[Dof::RShoulderFlex] = sit[Dof::LShoulderFlex] = 40 * kDeg;
    b.moveTo(sit, 2.2, "sit up");
    Posture crouch;
    crouch[Dof::Heading] = heading;
    crouch[Dof::PelvisPitch] = 35 * kDeg;
    crouch[Dof::TrunkFlex] = 25 * kDeg;
    crouch[Dof::RHipFlex] = crouch[Dof::LHipFlex] = 125 * kDeg;
    crouch[Dof::RKneeFlex] = crouch[Dof::LKneeFlex] = 125 * kDeg;
    crouch[Dof::RShoulderFlex] = crouch[Dof::LShoulderFlex] = 45 * kDeg;
    const double ahead = 0.35; // the feet come under the body ahead of where the hips lay, m
    const double cx = x + ahead * std::cos(heading);
    const double cy = y + ahead * std::sin(heading);
    b.moveTo(crouch.plantedAt(m, cx, cy, 0.0), 2.4, "draw the knees up and rise onto the feet");
    b.moveTo(Posture::standing(m, cx, cy, heading), 2.2, "stand up");
}

} // namespace inertialab
