#include "core/annotate/AnnotationImport.h"

#include "core/Error.h"
#include "core/annotate/AnnotationCsv.h"
#include "core/annotate/AnnotationFile.h"
#include "core/annotate/ElanFile.h"

#include <algorithm>
#include <cctype>

namespace inertialab {

void AnnotationImport::read(const std::filesystem::path& file, AnnotationSet& into)
{
    std::string e = file.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (e == ".eaf") {
        ElanFile::read(file, into);
    } else if (e == ".csv") {
        AnnotationCsv::read(file, into);
    } else if (e == ".json") {
        std::error_code ec;
        if (!std::filesystem::exists(file, ec)) {
            throw Error("the annotation file " + file.string() + " does not exist.");
        }
        const AnnotationSet read = AnnotationFile::load(file);
        AnnotationSet next = into;
        for (const VocabularyEntry& v : read.vocabulary().entries()) {
            AnnotationVocabulary vocabulary = next.vocabulary();
            if (vocabulary.add(v)) {
                next.setVocabulary(vocabulary);
            }
        }
        for (const std::string& tier : read.tiers()) {
            next.addTier(tier);
        }
        for (const Annotation& a : read.annotations()) {
            next.add(a);
        }
        next.reserveIdsBelow(read.nextIdNumber());
        into = std::move(next);
    } else {
        throw Error("annotations are read from .eaf (ELAN), .csv and .json files, not " +
                    file.string() + ".");
    }
}

} // namespace inertialab
