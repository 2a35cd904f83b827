#include "core/pipeline/ProcessingVersion.h"

#include <string>

namespace inertialab {
namespace {
/// Bump when the synchronization's or an estimator's results change.
constexpr int kProcessingRevision = 1;
} // namespace

std::string_view processingVersion()
{
    static const std::string version =
        std::string(INERTIALAB_VERSION) + "/processing-" + std::to_string(kProcessingRevision);
    return version;
}

} // namespace inertialab
