#include "app/cli/Commands.h"
#include "app/cli/TextTable.h"
#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/io/NewFolder.h"
#include "core/simulate/SessionSimulator.h"

#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

namespace inertialab::cli {
namespace {

std::vector<int> adlList(const std::string& text)
{
    if (text == "all") {
        return {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    }
    std::size_t used = 0;
    int adl = 0;
    try {
        adl = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || adl < 1 || adl > 10) {
        throw Error("--adl must be a thesis ADL number from 1 to 10, or 'all'; got '" + text +
                    "'.");
    }
    return {adl};
}

/// "thesis", "lower-body", "full-body" or location keys separated by commas; one node a segment.
std::vector<BodyLocation> locationList(const std::string& text)
{
    if (text == "thesis") {
        return {kThesisBodyLocations.begin(), kThesisBodyLocations.end()};
    }
    if (text == "lower-body") {
        return {kLowerBodyLocations.begin(), kLowerBodyLocations.end()};
    }
    if (text == "full-body") {
        return {kFullBodyLocations.begin(), kFullBodyLocations.end()};
    }
    std::vector<BodyLocation> out;
    std::map<Segment, BodyLocation> driven;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string key = text.substr(start, comma - start);
        const auto location = bodyLocationFromKey(key);
        if (!location) {
            throw Error("--locations names '" + key +
                        "'; give thesis, lower-body, full-body or locations " +
                        "separated by commas: " + allBodyLocationKeys() + ".");
        }
        const Segment segment = NodePlacement::segmentOf(*location);
        if (const auto [at, isNew] = driven.emplace(segment, *location); !isNew) {
            throw Error("--locations puts " + std::string(toKey(at->second)) + " and " + key +
                        " on one segment (the " + std::string(toKey(segment)) +
                        "); each segment takes one node.");
        }
        out.push_back(*location);
        start = comma + 1;
    }
    return out;
}

} // namespace

int runSimulate(const SimulateOptions& options)
{
    const std::vector<int> adls = options.bvh ? std::vector<int>{0} : adlList(options.adl);
    if (options.nearFalls + options.falls > 0 && (options.bvh || adls.size() > 1)) {
        throw Error(options.bvh ? "--near-falls and --falls are added to ADLs, not to BVH clips."
                                : "--near-falls and --falls need one ADL (1, 2 or 4-9); 'all' "
                                  "includes ADL 3, which rests seated, and ADL 10, which has no "
                                  "rests.");
    }
    if ((options.nearFalls > 0 || options.falls > 0) && !options.trial.empty()) {
        throw Error("--trial holds one event of its own; --near-falls and --falls are for "
                    "protocol sessions.");
    }
    if (!options.kind.empty() && options.trial != "near-fall" && options.trial != "fall") {
        throw Error("--kind names the loss of balance of a --trial near-fall or fall.");
    }
    if (options.trial == "adl" && (options.bvh || adls.size() > 1 || adls.front() > 9)) {
        throw Error("--trial adl holds one repetition of one ADL from 1 to 9 (--adl).");
    }
    nlohmann::json sessions = nlohmann::json::array();
    for (int adl : adls) {
        SimulationOptions o;
        o.adl = adl == 0 ? 10 : adl;
        o.bvh = options.bvh;
        o.seed = options.seed;
        o.repetitions = options.repetitions;
        o.noiseless = options.noiseless;
        o.calibrationRecordings = !options.noCalibration;
        o.dropProbability = options.dropProbability;
        o.clockPpmSigma = options.clockPpm;
        o.nearFalls = options.nearFalls;
        o.falls = options.falls;
        o.rateHz = options.rateHz;
        o.locations = locationList(options.locations);
        if (options.realistic) {
            o.makeRealistic();
        }
        o.sway = o.sway || options.sway;
        if (options.staggerS >= 0.0) {
            o.onsetStaggerS = options.staggerS;
        }
        if (options.format == "consensys") {
            o.format = SimulationOptions::Format::Consensys;
        } else if (options.format == "apdm") {
            o.format = SimulationOptions::Format::Apdm;
        }
        if (!options.trial.empty()) {
            TrialPlan plan;
            plan.event = options.trial == "near-fall" ? TrialEvent::NearFall
                         : options.trial == "fall"    ? TrialEvent::Fall
                                                      : TrialEvent::None;
            plan.adl = options.trial == "adl" ? o.adl : 0;
            for (BalanceLossKind k : kAllBalanceLossKinds) {
                if (toKey(k) == options.kind) {
                    plan.kind = k;
                }
            }
            o.trial = plan;
            // Laboratory trials: the nodes are started together, well before the person moves.
            o.minStartGapS = 0.0;
            o.maxStartGapS = 0.1;
        }
        const std::filesystem::path folder =
            adls.size() > 1
                ? options.output / ("adl" + std::string(adl < 10 ? "0" : "") + std::to_string(adl))
                : options.output;
        const auto started = std::chrono::steady_clock::now();
        // Written whole under a temporary name, or not at all: a failure (a bad BVH clip)
        // leaves nothing, and an existing session is never written over.
        NewFolder made(folder);
        const double duration =
            SessionSimulator(o).write(made.path(), [&](const std::string& what) {
                if (!options.json) {
                    std::cerr << "  " << what << "...\n";
                }
            });
        made.commit();
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        sessions.push_back({{"folder", folder.generic_string()},
                            {"adl", options.bvh ? nlohmann::json(nullptr) : nlohmann::json(o.adl)},
                            {"duration_s", duration},
                            {"seed", o.seed},
                            {"wall_time_s", seconds}});
        if (!options.json) {
            std::cout << "Wrote " << folder.generic_string() << ": "
                      << TextTable::number(duration, 1) << " s of "
                      << (options.bvh ? options.bvh->filename().string()
                                      : "ADL " + std::to_string(o.adl))
                      << ", seed " << o.seed << " (" << TextTable::number(seconds, 2) << " s)\n";
        }
    }
    if (options.json) {
        std::cout << nlohmann::json{{"sessions", sessions}}.dump(2) << '\n';
    }
    return 0;
}

int runSimulateDrift(const SimulateDriftOptions& options)
{
    std::filesystem::create_directories(options.output);
    std::mt19937_64 rng(options.seed);
    nlohmann::json truth = nlohmann::json::array();
    for (int id = 1; id <= options.nodes; ++id) {
        NodeErrorModel errors = NodeErrorModel::draw(NodeErrorParams{}, rng);
        const std::filesystem::path file = options.output / ("node" + std::to_string(id) + ".csv");
        SessionSimulator::writeStaticRecording(file, options.hours * 3600.0, errors,
                                               options.seed * 1000 +
                                                   static_cast<std::uint64_t>(id));
        truth.push_back(
            {{"id", id}, {"file", file.filename().string()}, {"errors", errors.toJson()}});
        std::cout << "Wrote " << file.generic_string() << '\n';
    }
    const nlohmann::json out = {
        {"schema_version", 1}, {"hours", options.hours}, {"seed", options.seed}, {"nodes", truth}};
    std::ofstream(options.output / "truth.json") << out.dump(2) << '\n';
    return 0;
}

void addSimulateCommand(CLI::App& app, Runner& selected)
{
    auto simulate = std::make_shared<SimulateOptions>();
    auto* simulateCmd = app.add_subcommand(
        "simulate", "Write a simulated session with ground truth (docs/simulator.md)");
    simulateCmd->add_option("--adl", simulate->adl, "Thesis ADL 1..10, or all")
        ->capture_default_str();
    simulateCmd->add_option("--seed", simulate->seed, "Random seed; same seed, same session")
        ->capture_default_str();
    simulateCmd
        ->add_option("--repetitions", simulate->repetitions,
                     "Repetitions of ADLs 1-9 or of a BVH clip (the protocol's 5)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    simulateCmd->add_option("--bvh", simulate->bvh, "Drive the body with a BVH clip instead")
        ->check(CLI::ExistingFile);
    simulateCmd->add_option("-o,--output", simulate->output, "Session folder to write")->required();
    simulateCmd->add_flag("--noiseless", simulate->noiseless,
                          "Ideal nodes: no noise, bias or drift");
    simulateCmd->add_flag("--no-calibration", simulate->noCalibration,
                          "Skip the calibration recordings (nodes use factory values)");
    simulateCmd
        ->add_option("--drop-rate", simulate->dropProbability,
                     "Chance per sample that a run of 1-5 samples is lost")
        ->check(CLI::Range(0.0, 0.1));
    simulateCmd->add_option("--clock-ppm", simulate->clockPpm, "Sigma of node clock error, ppm")
        ->check(CLI::Range(0.0, 1000.0));
    simulateCmd
        ->add_option("--near-falls", simulate->nearFalls,
                     "Near-falls (a trip or a slip, a recovery step, back to upright) added "
                     "at rests of ADLs 1, 2 and 4-9; at most one per repetition")
        ->check(CLI::Range(0, 1000));
    simulateCmd
        ->add_option("--falls", simulate->falls,
                     "Falls (a loss of balance to the floor, lying 3 s, getting up) added at "
                     "rests of ADLs 1, 2 and 4-9; with --near-falls at most one per repetition")
        ->check(CLI::Range(0, 1000));
    simulateCmd->add_flag(
        "--sway", simulate->sway,
        "The subject sways while standing still, as people do (docs/simulator.md)");
    simulateCmd->add_flag("--realistic", simulate->realistic,
                          "A subject who moves like people: --sway and segments setting off up "
                          "to 0.5 s apart (docs/simulator.md)");
    simulateCmd
        ->add_option("--stagger", simulate->staggerS,
                     "Segments set off up to this far apart when a movement starts, s")
        ->check(CLI::Range(0.0, 0.6));
    simulateCmd
        ->add_option("--trial", simulate->trial,
                     "A short laboratory trial (15-20 s, about 1 s of standing first) instead "
                     "of the protocol: near-fall, fall, adl (one repetition of --adl 1-9) or "
                     "standing")
        ->check(CLI::IsMember({"near-fall", "fall", "adl", "standing"}));
    simulateCmd
        ->add_option("--kind", simulate->kind,
                     "The trial's loss of balance: trip, slip, misstep or lateral (default: "
                     "drawn from the seed)")
        ->check(CLI::IsMember({"trip", "slip", "misstep", "lateral"}));
    simulateCmd
        ->add_option("--format", simulate->format,
                     "Node files: shimmer (SD-card logs, raw counts, free-running counters) or "
                     "consensys (Consensys exports, physical units, one shared clock) or apdm "
                     "(one APDM Opal HDF5 file for the set, physical units, one shared clock)")
        ->capture_default_str()
        ->check(CLI::IsMember({"shimmer", "consensys", "apdm"}));
    simulateCmd
        ->add_option("--locations", simulate->locations,
                     "Where the nodes are: thesis (its ten), lower-body (sacrum, thighs, shanks, "
                     "feet), full-body (all 15 segments) or keys separated by commas")
        ->capture_default_str();
    simulateCmd->add_option("--rate", simulate->rateHz, "Sampling rate, Hz")
        ->capture_default_str()
        ->check(CLI::Range(10.0, 1000.0));
    simulateCmd->add_flag("--json", simulate->json, "Print a JSON object");
    simulateCmd->callback(
        [simulate, &selected] { selected = [simulate] { return runSimulate(*simulate); }; });
}

void addSimulateDriftCommand(CLI::App& app, Runner& selected)
{
    auto simulateDrift = std::make_shared<SimulateDriftOptions>();
    auto* driftSimCmd = app.add_subcommand(
        "simulate-drift", "Write static overnight recordings of simulated nodes (thesis 5.2)");
    driftSimCmd->add_option("--hours", simulateDrift->hours, "Length, h")
        ->capture_default_str()
        ->check(CLI::Range(0.01, 100.0));
    driftSimCmd->add_option("--seed", simulateDrift->seed, "Random seed")->capture_default_str();
    driftSimCmd->add_option("--nodes", simulateDrift->nodes, "Number of nodes")
        ->capture_default_str()
        ->check(CLI::Range(1, 10));
    driftSimCmd->add_option("-o,--output", simulateDrift->output, "Folder to write")->required();
    driftSimCmd->callback([simulateDrift, &selected] {
        selected = [simulateDrift] { return runSimulateDrift(*simulateDrift); };
    });
}

} // namespace inertialab::cli
