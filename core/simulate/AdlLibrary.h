#pragma once

#include "core/session/SessionManifest.h"
#include "core/simulate/ProceduralMotion.h"

#include <string>

namespace inertialab {

/// The thesis's ten activities of daily living (5.4) as procedural motion, each following the
/// protocol: still for `leadInS` (nodes starting, then the zero-error window), then the
/// repetitions separated by rest, then 3 s still. ADL 10 is the full sequence, once.
class AdlLibrary {
public:
    static constexpr int kCount = 10;

    static std::string name(int adl);
    /// Throws std::out_of_range for adl outside 1..10.
    static ProceduralMotion build(int adl, const BodyModel& model, double leadInS,
                                  const ManifestProtocol& protocol = {});
};

} // namespace inertialab
