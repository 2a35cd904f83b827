#include "app/cli/Commands.h"
#include "app/cli/TextTable.h"
#include "core/analysis/SessionNearFalls.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/Session.h"
#include "core/simulate/GroundTruth.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace inertialab::cli {

int runNearFalls(const NearFallsOptions& options)
{
    const ProcessedSession processed = ProcessedSession::open(options.session);
    const Session& session = processed.session;
    const SynchronizedSession& synced = processed.requireSynced();
    for (const std::string& w : synced.report.warningLines()) {
        std::cerr << "warning: " << w << '\n';
    }
    NearFallDetector::Params params;
    params.alphaFactor = options.alphaFactor;
    params.alphaFloorDegS2 = options.alphaFloorDegS2;
    params.baselinePercentile = options.baselinePercentile;
    const SessionNearFalls::Result result = SessionNearFalls::find(session, synced, params);
    const bool hasTruth = GroundTruth::existsIn(session.folder());
    const std::vector<SessionNearFalls::TruthEvent> truth =
        hasTruth ? SessionNearFalls::eventsIn(session.folder(), synced)
                 : std::vector<SessionNearFalls::TruthEvent>{};
    const SessionNearFalls::Score score = SessionNearFalls::score(result, truth);

    if (options.json) {
        nlohmann::json candidates = nlohmann::json::array();
        for (const SessionNearFalls::Found& f : result.candidates) {
            candidates.push_back({{"kind", toKey(f.candidate.kind)},
                                  {"trigger", f.candidate.trigger},
                                  {"begin_s", toSeconds(f.range.begin)},
                                  {"end_s", toSeconds(f.range.end)},
                                  {"peak_s", toSeconds(f.peak)},
                                  {"score", f.candidate.score},
                                  {"peak_trunk_alpha_deg_s2", f.candidate.peakAlphaDegS2},
                                  {"peak_trunk_omega_deg_s", f.candidate.peakOmegaDegS},
                                  {"peak_waist_acc_g", f.candidate.peakWaistAccG},
                                  {"peak_leg_omega_deg_s", f.candidate.peakLegOmegaDegS},
                                  {"threshold_deg_s2", f.candidate.thresholdDegS2},
                                  {"recovered_after_s", f.candidate.recoveredAfterS},
                                  {"down_after_s", f.candidate.downAfterS},
                                  {"reason", f.candidate.reason}});
        }
        nlohmann::json out = {{"session", session.folder().generic_string()},
                              {"duration_s", result.durationS},
                              {"baseline",
                               {{"trunk_alpha_deg_s2", result.baseline.alphaDegS2},
                                {"trunk_omega_deg_s", result.baseline.omegaDegS},
                                {"waist_acc_g", result.baseline.waistAccG},
                                {"alpha_threshold_deg_s2", result.baseline.alphaThresholdDegS2}}},
                              {"candidates", candidates},
                              {"sync_warnings", synced.report.warningLines()}};
        if (hasTruth) {
            out["truth"] = {{"near_falls", score.truths},
                            {"found", score.found},
                            {"false_candidates", score.falseCandidates},
                            {"recall", score.recall()},
                            {"found_as_falls", score.foundAsFalls},
                            {"falls", score.falls},
                            {"falls_found", score.fallsFound},
                            {"falls_as_near_falls", score.fallsAsNearFalls},
                            {"fall_recall", score.fallRecall()},
                            {"false_per_hour", score.falsePerHour()}};
        }
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    std::cout << session.folder().generic_string() << ": " << result.candidates.size()
              << " candidates (near-falls and falls) in " << TextTable::number(result.durationS, 1)
              << " s (the trunk's usual angular acceleration while moving "
              << TextTable::number(result.baseline.alphaDegS2, 0) << " deg/s^2)\n";
    for (const SessionNearFalls::Found& f : result.candidates) {
        std::cout << "  " << formatTime(f.range.begin) << " - " << formatTime(f.range.end) << "  "
                  << toKey(f.candidate.kind) << "  score "
                  << TextTable::number(f.candidate.score, 2) << "  " << f.candidate.reason << '\n';
    }
    if (hasTruth) {
        std::cout << "Ground truth: " << score.found << " of " << score.truths
                  << " near-falls found, " << score.fallsFound << " of " << score.falls
                  << " falls found as falls, " << score.falseCandidates << " false candidates ("
                  << TextTable::number(score.falsePerHour(), 1) << " per hour)\n";
    }
    return 0;
}

void addNearFallsCommand(CLI::App& app, Runner& selected)
{
    auto nearFalls = std::make_shared<NearFallsOptions>();
    auto* nearFallsCmd = app.add_subcommand(
        "near-falls",
        "Find near-fall candidates from the back and waist nodes (docs/near-falls.md)");
    nearFallsCmd->add_option("SESSION", nearFalls->session, "Session folder (or its session.json)")
        ->required();
    nearFallsCmd
        ->add_option("--alpha-factor", nearFalls->alphaFactor,
                     "Trunk angular acceleration threshold, times the person's baseline")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 100.0));
    nearFallsCmd
        ->add_option("--alpha-floor", nearFalls->alphaFloorDegS2,
                     "Lowest trunk angular acceleration threshold, deg/s^2")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 100000.0));
    nearFallsCmd
        ->add_option("--baseline-percentile", nearFalls->baselinePercentile,
                     "Percentile of the trunk's movement that is the person's baseline, 0-1")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 0.999));
    nearFallsCmd->add_flag("--json", nearFalls->json, "Print a JSON object (docs/cli.md)");
    nearFallsCmd->callback(
        [nearFalls, &selected] { selected = [nearFalls] { return runNearFalls(*nearFalls); }; });
}

} // namespace inertialab::cli
