#pragma once

#include <string_view>

namespace inertialab {

/// The version of the processing a cached result was computed by (docs/cache.md): the release
/// and a revision of the steps whose results are cached. Bump kProcessingRevision
/// (ProcessingVersion.cpp) whenever a change alters what the synchronization or the orientation
/// estimators give, so that no result of older code is ever read back as this code's.
std::string_view processingVersion();

} // namespace inertialab
