#include "app/cli/Commands.h"
#include "app/cli/SaveOrHint.h"
#include "core/Error.h"
#include "core/analysis/SessionNearFalls.h"
#include "core/annotate/AnnotationExport.h"
#include "core/annotate/AnnotationFile.h"
#include "core/annotate/AnnotationImport.h"
#include "core/annotate/AnnotationProposals.h"
#include "core/annotate/ElanFile.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/OutputCheck.h"
#include "core/session/Session.h"
#include "core/video/VideoSyncSettings.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

namespace inertialab::cli {
int runAnnotations(const AnnotationsOptions& options)
{
    const ProcessedSession processed = ProcessedSession::open(options.session);
    const Session& session = processed.session;
    const std::filesystem::path file = AnnotationFile::pathIn(session.folder());
    // Before anything changes: no export may land on what this command reads.
    std::vector<std::filesystem::path> inputs = session.rawFiles();
    inputs.push_back(file);
    inputs.insert(inputs.end(), options.imports.begin(), options.imports.end());
    for (const std::filesystem::path& out : options.exports) {
        OutputCheck::refuse(out, inputs);
    }
    AnnotationSet set = AnnotationFile::load(file);
    bool changed = false;

    bool warned = false;
    auto sync = [&]() -> const SynchronizedSession& {
        const SynchronizedSession& synced = processed.requireSynced();
        if (!warned) {
            for (const std::string& w : synced.report.warningLines()) {
                std::cerr << "warning: " << w << '\n';
            }
            warned = true;
        }
        return synced;
    };
    for (const std::filesystem::path& in : options.imports) {
        AnnotationImport::read(in, set);
        changed = true;
    }
    for (const std::string& what : options.propose) {
        if (what == "repetitions") {
            std::vector<Annotation> proposals = AnnotationProposals::repetitions(session, sync());
            for (const Annotation& a : proposals) {
                // Issue 22: the set's own error named neither the file nor what to do.
                if (!set.vocabulary().contains(a.label)) {
                    throw Error("the vocabulary has no label \"" + a.label +
                                    "\", which repetition proposals use: add {\"value\": \"" +
                                    a.label +
                                    "\"} to its \"vocabulary\" list (docs/annotations.md).",
                                file);
                }
            }
            set.replaceTier(AnnotationProposals::kRepetitionTier, std::move(proposals));
        } else if (what == "near-falls") {
            set.replaceTier(
                AnnotationProposals::kNearFallTier,
                AnnotationProposals::nearFalls(SessionNearFalls::find(session, sync())));
        } else {
            throw Error("--propose takes repetitions or near-falls, not \"" + what + "\".");
        }
        changed = true;
    }
    if (changed && !options.noSave) {
        saveOrHint([&] { AnnotationFile::save(set, file); });
    }
    for (const std::filesystem::path& out : options.exports) {
        // ELAN links the videos, with the offsets the user saved, from the timeline's 0.
        std::string e = out.extension().string();
        std::transform(e.begin(), e.end(), e.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        const bool elan = e == ".eaf";
        AnnotationExport::write(
            set, out, session,
            VideoSyncSettings::applied(session.folder(), session.manifest().videos),
            elan ? sync().report.commonBeginTime() : TimeNs{0});
    }

    if (options.json) {
        nlohmann::json list = nlohmann::json::array();
        for (const Annotation& a : set.annotations()) {
            list.push_back({{"id", a.id},
                            {"tier", a.tier},
                            {"label", a.label},
                            {"begin_s", toSeconds(a.begin)},
                            {"end_s", toSeconds(a.end)},
                            {"text", a.text},
                            {"author", a.author}});
        }
        std::cout << nlohmann::json{{"session", session.folder().generic_string()},
                                    {"file", file.generic_string()},
                                    {"saved", changed && !options.noSave},
                                    {"tiers", set.tiers()},
                                    {"annotations", list}}
                         .dump(2)
                  << '\n';
        return 0;
    }
    std::cout << session.folder().generic_string() << ": " << set.annotations().size()
              << " annotations"
              << (!changed         ? " in " + file.generic_string()
                  : options.noSave ? " (not saved)"
                                   : ", saved to " + file.generic_string())
              << '\n';
    for (const std::string& tier : set.tiers()) {
        std::size_t count = 0;
        for (const Annotation& a : set.annotations()) {
            count += a.tier == tier ? 1 : 0;
        }
        std::cout << "  " << tier << ": " << count << '\n';
    }
    for (const std::filesystem::path& out : options.exports) {
        std::cout << "Wrote " << out.generic_string() << '\n';
    }
    return 0;
}

void addAnnotationsCommand(CLI::App& app, Runner& selected)
{
    auto annotations = std::make_shared<AnnotationsOptions>();
    auto* annotationsCmd = app.add_subcommand(
        "annotations",
        "List, propose, import and export a session's annotations (docs/annotations.md)");
    annotationsCmd
        ->add_option("SESSION", annotations->session, "Session folder (or its session.json)")
        ->required();
    annotationsCmd
        ->add_option("--propose", annotations->propose,
                     "Add proposals as their own tier, replacing earlier ones: repetitions, "
                     "near-falls")
        ->check(CLI::IsMember({"repetitions", "near-falls"}));
    annotationsCmd->add_option("--import", annotations->imports, "Add an ELAN .eaf or a .csv file")
        ->check(CLI::ExistingFile);
    annotationsCmd->add_option("--export", annotations->exports,
                               "Write the annotations to a .eaf, .csv or .json file");
    annotationsCmd->add_flag("--no-save", annotations->noSave,
                             "Leave processing/annotations.json as it is");
    annotationsCmd->add_flag("--json", annotations->json, "Print a JSON object (docs/cli.md)");
    annotationsCmd->callback([annotations, &selected] {
        selected = [annotations] { return runAnnotations(*annotations); };
    });
}

} // namespace inertialab::cli
