#pragma once

#include "core/annotate/AnnotationSet.h"

#include <filesystem>

namespace inertialab {

/// Reads annotations from a file the user names, by its extension: ELAN .eaf, .csv
/// (AnnotationCsv) or InertiaLab's own .json (AnnotationFile). They are added to `into`; a
/// file that cannot be read throws (FormatError naming the file and line) and adds nothing.
class AnnotationImport {
public:
    static void read(const std::filesystem::path& file, AnnotationSet& into);
};

} // namespace inertialab
