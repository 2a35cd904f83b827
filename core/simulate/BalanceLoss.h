#pragma once

#include "core/session/AdlProtocol.h"
#include "core/simulate/ProceduralMotion.h"

#include <array>
#include <random>
#include <string>
#include <string_view>

namespace inertialab {

/// How balance is lost (docs/simulator.md, "Near-falls and falls"): the shapes real near-falls
/// take in the laboratory studies of perturbed gait.
enum class BalanceLossKind {
    Trip,    ///< the swing foot stops: the body pitches forward over it
    Slip,    ///< the stance foot slides forward: the body falls backward, the pelvis drops
    Misstep, ///< a foot lands on nothing or on an edge: the knee gives, the body lurches
    Lateral, ///< the body tips sideways over one foot
};
constexpr std::array<BalanceLossKind, 4> kAllBalanceLossKinds = {
    BalanceLossKind::Trip, BalanceLossKind::Slip, BalanceLossKind::Misstep,
    BalanceLossKind::Lateral};

/// "trip", "slip", "misstep", "lateral".
std::string_view toKey(BalanceLossKind kind);

/// Appends a loss of balance to a motion, from the builder's current standing posture. With a
/// recovery (a near-fall): the loss, one or two recovery steps with the arms reacting, and back
/// to upright where the steps ended. Without (a fall): the loss, the descent to the floor and
/// lying there. Phases are labelled "<near-fall|fall>: <kind>: <what>", so the ground truth names
/// every event and its kind; sizes and speeds are drawn from `rng`.
class BalanceLoss {
public:
    static constexpr const char* kNearFallPrefix = AdlProtocol::kNearFallPrefix;
    static constexpr const char* kFallPrefix = AdlProtocol::kFallPrefix;

    static void appendNearFall(MotionBuilder& b, BalanceLossKind kind, std::mt19937_64& rng);
    /// Ends lying on the floor, still, after `lyingS` seconds labelled "lying after the fall".
    static void appendFall(MotionBuilder& b, BalanceLossKind kind, double lyingS,
                           std::mt19937_64& rng);
    /// From lying anywhere on the floor: roll onto the back, sit up, rise, stand (where the
    /// person lies), facing `heading` (rad).
    static void appendGetUp(MotionBuilder& b, double heading);
};

} // namespace inertialab
