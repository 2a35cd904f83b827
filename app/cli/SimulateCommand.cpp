#include "app/cli/Commands.h"
#include "app/cli/TextTable.h"
#include "core/Error.h"
#include "core/simulate/SessionSimulator.h"

#include <chrono>
#include <fstream>
#include <iostream>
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
        if (options.realistic) {
            o.makeRealistic();
        }
        o.sway = o.sway || options.sway;
        if (options.staggerS >= 0.0) {
            o.onsetStaggerS = options.staggerS;
        }
        if (options.format == "consensys") {
            o.format = SimulationOptions::Format::Consensys;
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
        const double duration = SessionSimulator(o).write(folder, [&](const std::string& what) {
            if (!options.json) {
                std::cerr << "  " << what << "...\n";
            }
        });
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

} // namespace inertialab::cli
