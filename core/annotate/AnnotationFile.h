#pragma once

#include "core/annotate/AnnotationSet.h"

#include <filesystem>

namespace inertialab {

/// A session's annotations on disk: processing/annotations.json (docs/annotations.md), saved
/// atomically. Loading what was saved gives the same set, ids and times to the nanosecond.
class AnnotationFile {
public:
    static std::filesystem::path pathIn(const std::filesystem::path& sessionFolder);

    static void save(const AnnotationSet& set, const std::filesystem::path& file);
    /// An empty set with the default vocabulary when the file does not exist. Throws FormatError
    /// naming the file and the annotation when it cannot be read.
    static AnnotationSet load(const std::filesystem::path& file);
};

} // namespace inertialab
