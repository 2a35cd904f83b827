#pragma once

#include "core/annotate/AnnotationSet.h"

#include <filesystem>
#include <string>
#include <vector>

namespace inertialab {

/// ELAN annotation documents (.eaf, EAF 3.0; 2.x read too), so that annotations move between
/// InertiaLab and ELAN. Tiers become top-level tiers whose annotations take their label from
/// one controlled vocabulary ("inertialab-labels"); free text goes to a child tier
/// "<tier> (text)" of symbolic associations; the author is the tier's ANNOTATOR. EAF keeps
/// milliseconds and has no per-annotation author or times, so those do not survive a round
/// trip (docs/annotations.md).
class ElanFile {
public:
    /// A linked video: its path relative to the .eaf and where the timeline's zero falls in it.
    struct Media {
        std::string relativePath; ///< e.g. "../videos/front.mp4"
        std::string url;          ///< absolute, "file:///..." (relativePath when empty)
        std::string mimeType = "video/mp4";
        TimeNs timeOrigin = 0; ///< media time at timeline zero, ns (ELAN keeps ms)
    };

    static std::string write(const AnnotationSet& set, const std::vector<Media>& media = {},
                             const std::string& date = utcNowIso8601());
    static void save(const AnnotationSet& set, const std::filesystem::path& file,
                     const std::vector<Media>& media = {});

    /// Adds the document's annotations to `into`, and its vocabulary's entries that `into`
    /// lacks. Ids already used are replaced by fresh ones. Throws FormatError naming the file
    /// and line; `into` is unchanged then.
    static void read(const std::filesystem::path& file, AnnotationSet& into);
};

} // namespace inertialab
