#pragma once

#include "core/annotate/AnnotationSet.h"

#include <filesystem>
#include <string>

namespace inertialab {

/// Annotations as CSV (RFC 4180: comma-separated, fields with commas, quotes or line breaks in
/// double quotes), one row per annotation under the header
/// id,tier,label,begin_s,end_s,text,author,created,modified. Times are seconds on the timeline
/// with nine decimals, so a round trip keeps every nanosecond.
class AnnotationCsv {
public:
    static std::string write(const AnnotationSet& set);
    static void save(const AnnotationSet& set, const std::filesystem::path& file);

    /// Adds the file's rows to `into` (new tiers too). Labels must be in its vocabulary; ids
    /// already used are replaced by fresh ones. Throws FormatError naming the file and line.
    static void read(const std::filesystem::path& file, AnnotationSet& into);
};

} // namespace inertialab
