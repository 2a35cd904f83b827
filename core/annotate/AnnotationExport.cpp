#include "core/annotate/AnnotationExport.h"

#include "core/Error.h"
#include "core/annotate/AnnotationCsv.h"
#include "core/annotate/AnnotationFile.h"
#include "core/session/Session.h"

#include <algorithm>
#include <cctype>

namespace inertialab {
namespace {

std::string extensionOf(const std::filesystem::path& file)
{
    std::string e = file.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
}

} // namespace

std::vector<ElanFile::Media> AnnotationExport::mediaFor(const Session& session,
                                                        const std::vector<ManifestVideo>& videos,
                                                        TimeNs timelineZero,
                                                        const std::filesystem::path& eaf)
{
    std::vector<ElanFile::Media> out;
    const std::filesystem::path eafFolder =
        std::filesystem::absolute(eaf).lexically_normal().parent_path();
    for (const ManifestVideo& v : videos) {
        const std::filesystem::path file =
            std::filesystem::absolute(session.resolve(v.file)).lexically_normal();
        out.push_back({file.lexically_relative(eafFolder).generic_string(),
                       "file://" + file.generic_string(),
                       extensionOf(file) == ".mov" ? "video/quicktime" : "video/mp4",
                       timelineZero - v.offset});
    }
    return out;
}

void AnnotationExport::write(const AnnotationSet& set, const std::filesystem::path& file,
                             const Session& session, const std::vector<ManifestVideo>& videos,
                             TimeNs timelineZero)
{
    const std::string e = extensionOf(file);
    if (e == ".eaf") {
        ElanFile::save(set, file, mediaFor(session, videos, timelineZero, file));
    } else if (e == ".csv") {
        AnnotationCsv::save(set, file);
    } else if (e == ".json") {
        AnnotationFile::save(set, file);
    } else {
        throw Error("annotations are written to .eaf (ELAN), .csv and .json files, not " +
                    file.string() + ".");
    }
}

} // namespace inertialab
