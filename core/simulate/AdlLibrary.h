#pragma once

#include "core/session/SessionManifest.h"
#include "core/simulate/ProceduralMotion.h"

#include <cstdint>
#include <string>

namespace inertialab {

/// Near-falls to add: a trip forward or a slip backward, then a recovery step and back to
/// upright, each at the start of a rest between repetitions (spread over the session), the
/// person standing. Every phase of one is labelled "near-fall: ...". The seed varies their
/// direction, size and speed.
struct NearFallPlan {
    int count = 0;
    std::uint64_t seed = 1;
};

/// The thesis's ten activities of daily living (5.4) as procedural motion, each following the
/// protocol: still for `leadInS` (nodes starting, then the zero-error window), then the
/// repetitions separated by rest, then 3 s still. ADL 10 is the full sequence, once.
class AdlLibrary {
public:
    static constexpr int kCount = 10;

    static constexpr const char* kNearFallPhasePrefix = "near-fall";

    static std::string name(int adl);
    /// Throws std::out_of_range for adl outside 1..10, std::invalid_argument for near-falls an
    /// ADL cannot hold (more than its repetitions; ADL 3 rests seated, ADL 10 has no rests).
    static ProceduralMotion build(int adl, const BodyModel& model, double leadInS,
                                  const ManifestProtocol& protocol = {},
                                  const NearFallPlan& nearFalls = {});
};

} // namespace inertialab
