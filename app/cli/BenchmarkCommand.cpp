#include "app/cli/Commands.h"
#include "app/cli/PositiveNumber.h"
#include "app/cli/TextTable.h"
#include "core/analysis/BroadEvaluation.h"
#include "core/analysis/SessionOrientationEvaluation.h"
#include "core/io/BroadTrial.h"
#include "core/orientation/EstimatorRegistry.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace inertialab::cli {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::vector<std::string> checkedIds(const std::vector<std::string>& requested)
{
    std::vector<std::string> ids = requested.empty() ? EstimatorRegistry::ids() : requested;
    for (const std::string& id : ids) {
        EstimatorRegistry::create(id, 0.02); // unknown ids fail before any work
    }
    return ids;
}

} // namespace

int runBenchmarkBroad(const BenchmarkBroadOptions& options)
{
    const std::vector<std::string> ids = checkedIds(options.estimators);
    nlohmann::json trials = nlohmann::json::array();
    std::map<std::string, double> sumNative;
    std::map<std::string, double> sumResampled;
    TextTable table({"trial", "estimator", "native Hz", "inclination RMSE deg", "resampled Hz",
                     "inclination RMSE deg "});
    for (const std::filesystem::path& file : options.files) {
        const BroadTrial trial = BroadTrial::load(file);
        const BroadEvaluation::Prepared native = BroadEvaluation::prepare(trial, 0.0);
        const BroadEvaluation::Prepared resampled = BroadEvaluation::prepare(trial, options.rateHz);
        nlohmann::json results = nlohmann::json::object();
        for (const std::string& id : ids) {
            const BroadScore a = BroadEvaluation::score(native, id);
            const BroadScore b = BroadEvaluation::score(resampled, id);
            sumNative[id] += a.inclinationRmseDeg;
            sumResampled[id] += b.inclinationRmseDeg;
            results[id] = {
                {"native", {{"rate_hz", a.rateHz}, {"inclination_rmse_deg", a.inclinationRmseDeg}}},
                {"resampled",
                 {{"rate_hz", b.rateHz}, {"inclination_rmse_deg", b.inclinationRmseDeg}}},
                {"samples_counted", b.samples}};
            table.addRow({file.filename().string(), id, TextTable::number(a.rateHz, 1),
                          TextTable::number(a.inclinationRmseDeg, 3),
                          TextTable::number(b.rateHz, 1),
                          TextTable::number(b.inclinationRmseDeg, 3)});
        }
        trials.push_back(
            {{"file", file.generic_string()},
             {"native_rate_hz", trial.rateHz},
             {"samples", trial.size()},
             {"zero_error_deg_s",
              {native.zeroErrorRadS.x() * kDegPerRad, native.zeroErrorRadS.y() * kDegPerRad,
               native.zeroErrorRadS.z() * kDegPerRad}},
             {"results", results}});
    }
    const auto n = static_cast<double>(options.files.size());
    nlohmann::json mean = nlohmann::json::object();
    nlohmann::json meanNative = nlohmann::json::object();
    for (const std::string& id : ids) {
        mean[id] = {{"inclination_rmse_deg", sumResampled[id] / n}};
        meanNative[id] = {{"inclination_rmse_deg", sumNative[id] / n}};
    }
    if (options.json) {
        std::cout << nlohmann::json{{"target_rate_hz", options.rateHz},
                                    {"trials", trials},
                                    {"mean", mean},
                                    {"mean_native", meanNative}}
                         .dump(2)
                  << '\n';
        return 0;
    }
    table.print(std::cout);
    std::cout << "\nMean over " << options.files.size() << " trial(s), inclination RMSE (deg):\n";
    for (const std::string& id : ids) {
        std::cout << "  " << id << ": " << TextTable::number(sumResampled[id] / n, 3) << " at ~"
                  << options.rateHz << " Hz, " << TextTable::number(sumNative[id] / n, 3)
                  << " native\n";
    }
    return 0;
}

int runBenchmarkSessions(const BenchmarkSessionsOptions& options)
{
    const std::vector<std::string> ids = checkedIds(options.estimators);
    nlohmann::json sessions = nlohmann::json::array();
    std::map<std::string, double> sumMean;
    std::map<std::string, double> worstNode;
    TextTable table(
        {"session", "estimator", "mean RMSE deg", "worst node", "worst RMSE deg", "max deg"});
    for (const std::filesystem::path& folder : options.sessions) {
        const SessionOrientationEvaluation::Prepared data =
            SessionOrientationEvaluation::prepare(folder);
        nlohmann::json results = nlohmann::json::object();
        for (const std::string& id : ids) {
            const std::vector<NodeOrientationScore> scores =
                SessionOrientationEvaluation::score(data, id);
            nlohmann::json nodes = nlohmann::json::array();
            double sum = 0.0;
            double maxDeg = 0.0;
            const NodeOrientationScore* worst = nullptr;
            for (const NodeOrientationScore& s : scores) {
                sum += s.inclinationRmseDeg;
                maxDeg = std::max(maxDeg, s.inclinationMaxDeg);
                if (worst == nullptr || s.inclinationRmseDeg > worst->inclinationRmseDeg) {
                    worst = &s;
                }
                nodes.push_back({{"id", s.id},
                                 {"location", std::string(toKey(s.location))},
                                 {"inclination_rmse_deg", s.inclinationRmseDeg},
                                 {"inclination_max_deg", s.inclinationMaxDeg},
                                 {"samples", s.samples}});
            }
            const double mean = scores.empty() ? 0.0 : sum / static_cast<double>(scores.size());
            sumMean[id] += mean;
            const double worstRmse = worst != nullptr ? worst->inclinationRmseDeg : 0.0;
            worstNode[id] = std::max(worstNode[id], worstRmse);
            results[id] = {{"mean_inclination_rmse_deg", mean},
                           {"worst_inclination_rmse_deg", worstRmse},
                           {"nodes", nodes}};
            table.addRow({folder.filename().string(), id, TextTable::number(mean, 3),
                          worst != nullptr ? toLabel(worst->location) : "-",
                          TextTable::number(worstRmse, 3), TextTable::number(maxDeg, 2)});
        }
        sessions.push_back({{"session", folder.generic_string()}, {"results", results}});
    }
    const auto n = static_cast<double>(options.sessions.size());
    nlohmann::json mean = nlohmann::json::object();
    for (const std::string& id : ids) {
        mean[id] = {{"inclination_rmse_deg", sumMean[id] / n},
                    {"worst_node_inclination_rmse_deg", worstNode[id]}};
    }
    if (options.json) {
        std::cout << nlohmann::json{{"sessions", sessions}, {"mean", mean}}.dump(2) << '\n';
        return 0;
    }
    table.print(std::cout);
    std::cout << "\nOver " << options.sessions.size()
              << " session(s), inclination RMSE (deg), mean of the nodes and worst node:\n";
    for (const std::string& id : ids) {
        std::cout << "  " << id << ": " << TextTable::number(sumMean[id] / n, 3) << " mean, "
                  << TextTable::number(worstNode[id], 3) << " worst\n";
    }
    return 0;
}

void addBenchmarkCommand(CLI::App& app, Runner& selected)
{
    auto broad = std::make_shared<BenchmarkBroadOptions>();
    auto sessions = std::make_shared<BenchmarkSessionsOptions>();
    auto* benchmarkCmd =
        app.add_subcommand("benchmark", "Measure orientation estimators against a reference");
    benchmarkCmd->require_subcommand(1);
    auto* broadCmd = benchmarkCmd->add_subcommand(
        "broad", "Inclination RMSE per estimator on BROAD trials (HDF5), native and resampled");
    broadCmd->add_option("FILES", broad->files, "BROAD trial files (.hdf5)")->required();
    broadCmd->add_option("--rate", broad->rateHz, "Resample to about this rate, Hz")
        ->capture_default_str()
        ->check(positiveNumber());
    broadCmd
        ->add_option("--estimator", broad->estimators,
                     "Estimator ids, comma-separated (default: all)")
        ->delimiter(',');
    broadCmd->add_flag("--json", broad->json, "Print a JSON object (docs/cli.md)");
    auto* sessionsCmd = benchmarkCmd->add_subcommand(
        "sessions", "Inclination RMSE per estimator and node on simulated sessions (ground truth)");
    sessionsCmd->add_option("SESSIONS", sessions->sessions, "Session folders with ground_truth/")
        ->required();
    sessionsCmd
        ->add_option("--estimator", sessions->estimators,
                     "Estimator ids, comma-separated (default: all)")
        ->delimiter(',');
    sessionsCmd->add_flag("--json", sessions->json, "Print a JSON object (docs/cli.md)");
    broadCmd->callback(
        [broad, &selected] { selected = [broad] { return runBenchmarkBroad(*broad); }; });
    sessionsCmd->callback([sessions, &selected] {
        selected = [sessions] { return runBenchmarkSessions(*sessions); };
    });
}

} // namespace inertialab::cli
