#include "core/annotate/AnnotationFile.h"

#include "core/Error.h"
#include "core/io/VersionedJsonFile.h"
#include "core/session/ProcessingFolder.h"

#include <nlohmann/json.hpp>

namespace inertialab {
namespace {
constexpr int kSchemaVersion = 1;
} // namespace

std::filesystem::path AnnotationFile::pathIn(const std::filesystem::path& sessionFolder)
{
    return ProcessingFolder::annotations(sessionFolder);
}

void AnnotationFile::save(const AnnotationSet& set, const std::filesystem::path& file)
{
    nlohmann::json vocabulary = nlohmann::json::array();
    for (const VocabularyEntry& e : set.vocabulary().entries()) {
        vocabulary.push_back({{"value", e.value}, {"description", e.description}});
    }
    nlohmann::json annotations = nlohmann::json::array();
    for (const Annotation& a : set.annotations()) {
        annotations.push_back({{"id", a.id},
                               {"tier", a.tier},
                               {"label", a.label},
                               {"begin_ns", a.begin},
                               {"end_ns", a.end},
                               {"text", a.text},
                               {"author", a.author},
                               {"created", a.created},
                               {"modified", a.modified}});
    }
    VersionedJsonFile::save(file, kSchemaVersion,
                            {{"vocabulary", vocabulary},
                             {"tiers", set.tiers()},
                             {"next_id", set.nextIdNumber()},
                             {"annotations", annotations}});
}

AnnotationSet AnnotationFile::load(const std::filesystem::path& file)
{
    AnnotationSet set;
    VersionedJsonFile::load(file, kSchemaVersion, "annotation", [&](const nlohmann::json& j) {
        std::vector<VocabularyEntry> entries;
        for (const nlohmann::json& e : j.at("vocabulary")) {
            entries.push_back({e.at("value").get<std::string>(), e.value("description", "")});
        }
        set.setVocabulary(AnnotationVocabulary(std::move(entries)));
        for (const nlohmann::json& t : j.at("tiers")) {
            set.addTier(t.get<std::string>());
        }
        std::size_t n = 0;
        for (const nlohmann::json& a : j.at("annotations")) {
            ++n;
            Annotation x;
            x.id = a.at("id").get<std::string>();
            x.tier = a.at("tier").get<std::string>();
            x.label = a.at("label").get<std::string>();
            x.begin = a.at("begin_ns").get<TimeNs>();
            x.end = a.at("end_ns").get<TimeNs>();
            x.text = a.value("text", "");
            x.author = a.value("author", "");
            x.created = a.value("created", "");
            x.modified = a.value("modified", "");
            if (set.find(x.id) != nullptr) {
                throw FormatError("annotation " + std::to_string(n) + " repeats the id " + x.id +
                                      "; ids must be unique.",
                                  file);
            }
            try {
                set.add(x);
            } catch (const FormatError&) {
                throw;
            } catch (const Error& e) {
                throw FormatError(
                    "annotation " + std::to_string(n) + " (" + x.id + "): " + e.sentence(), file);
            }
        }
        set.reserveIdsBelow(j.value("next_id", 1L));
    });
    return set;
}

} // namespace inertialab
