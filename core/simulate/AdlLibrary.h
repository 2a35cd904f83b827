#pragma once

#include "core/session/AdlProtocol.h"
#include "core/session/SessionManifest.h"
#include "core/simulate/BalanceLoss.h"
#include "core/simulate/ProceduralMotion.h"

#include <cstdint>
#include <optional>
#include <string>

namespace inertialab {

/// Near-falls and falls to add (BalanceLoss: trips, slips, missteps, sideways losses), each at
/// the start of a rest between repetitions (spread over the session), the person standing. A
/// near-fall recovers and steps back to the start; after a fall the person lies 3 s, gets up
/// and walks back. Phases are labelled "near-fall: <kind>: ..." and "fall: <kind>: ...". The
/// seed draws which are falls, the kinds, sizes and speeds.
struct NearFallPlan {
    int count = 0; ///< near-falls
    std::uint64_t seed = 1;
    int falls = 0;
};

/// How briskly the person moves: voluntary movements take `tempo` times the protocol's time
/// (MotionBuilder::setTempo); reactions to a loss of balance keep theirs.
struct Tempo {
    double tempo = 1.0;
};

/// What a short laboratory trial holds.
enum class TrialEvent {
    None,     ///< an ordinary activity only
    NearFall, ///< a loss of balance with recovery
    Fall,     ///< a loss of balance ending on the floor
};

/// A short trial as laboratories record them (15-20 s, the recording started while the person
/// already stands, about a second before they move): a few steps of walking (or standing) and
/// the event, then standing, walking on or lying to the end; or one repetition of an ADL.
struct TrialPlan {
    TrialEvent event = TrialEvent::NearFall;
    std::optional<BalanceLossKind> kind; ///< drawn from the seed when empty
    int adl = 0;                         ///< for TrialEvent::None: 1-9, or 0 for standing quietly
    std::uint64_t seed = 1;
    /// The event ends a few steps of walking (true) or comes from standing (false); empty:
    /// walking, except for half the sideways losses.
    std::optional<bool> walking;
};

/// The thesis's ten activities of daily living (5.4) as procedural motion, each following the
/// protocol: still for `leadInS` (nodes starting, then the zero-error window), then the
/// repetitions separated by rest, then 3 s still. ADL 10 is the full sequence, once.
class AdlLibrary {
public:
    static constexpr int kCount = AdlProtocol::kCount; ///< names: AdlProtocol::name

    /// Throws std::out_of_range for adl outside 1..10, std::invalid_argument for near-falls an
    /// ADL cannot hold (more than its repetitions; ADL 3 rests seated, ADL 10 has no rests).
    static ProceduralMotion build(int adl, const BodyModel& model, double leadInS,
                                  const ManifestProtocol& protocol = {},
                                  const NearFallPlan& nearFalls = {}, Tempo tempo = {});
    /// A short trial: `leadInS` still (the nodes starting and about a second of standing), then
    /// the plan, 15-20 s in all. Throws std::out_of_range for an ADL outside 0..9.
    static ProceduralMotion buildTrial(const TrialPlan& plan, const BodyModel& model,
                                       double leadInS, Tempo tempo = {});
};

} // namespace inertialab
