#pragma once

#include "core/Time.h"
#include "core/annotate/AnnotationSet.h"
#include "core/annotate/ElanFile.h"
#include "core/session/SessionManifest.h"

#include <filesystem>
#include <vector>

namespace inertialab {

class Session;

/// Writes annotations to a file the user names, by its extension (the counterpart of
/// AnnotationImport): ELAN .eaf with the session's videos linked, .csv (AnnotationCsv) or
/// InertiaLab's own .json (AnnotationFile). Atomic; throws Error naming the file for another
/// extension or a file that cannot be written. The CLI's `annotations --export` and the
/// workbench's Annotations panel both write through it.
class AnnotationExport {
public:
    /// `videos` with the offsets to use (the user's), `timelineZero` the session time of the
    /// timeline's 0 (SyncReport::commonBeginTime()): where it falls in each video, for ELAN.
    static void write(const AnnotationSet& set, const std::filesystem::path& file,
                      const Session& session, const std::vector<ManifestVideo>& videos,
                      TimeNs timelineZero);

    /// The videos for ELAN, relative to the .eaf.
    static std::vector<ElanFile::Media> mediaFor(const Session& session,
                                                 const std::vector<ManifestVideo>& videos,
                                                 TimeNs timelineZero,
                                                 const std::filesystem::path& eaf);
};

} // namespace inertialab
