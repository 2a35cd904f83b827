#pragma once

#include "core/analysis/SessionNearFalls.h"
#include "core/annotate/Annotation.h"

#include <string>
#include <vector>

namespace inertialab {

class Session;
struct SynchronizedSession;

/// Annotations InertiaLab proposes for the user to accept, reject or adjust: one per ADL
/// repetition (RepetitionSegmenter) and one per near-fall candidate (SessionNearFalls). They
/// carry no id; adding them to a set gives them one.
class AnnotationProposals {
public:
    static constexpr const char* kRepetitionTier = "ADL (proposed)";
    static constexpr const char* kNearFallTier = "near-fall candidates";

    /// Labelled "ADL <n>" when the manifest names the ADL, else "note"; the text numbers them.
    static std::vector<Annotation> repetitions(const Session& session,
                                               const SynchronizedSession& synced,
                                               const std::string& author = "InertiaLab");
    /// Labelled "near-fall"; the text is the score and the detector's reason.
    static std::vector<Annotation> nearFalls(const SessionNearFalls::Result& found,
                                             const std::string& author = "InertiaLab");
};

} // namespace inertialab
