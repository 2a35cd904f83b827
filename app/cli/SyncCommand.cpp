#include "app/cli/Commands.h"
#include "app/cli/SaveOrHint.h"
#include "app/cli/TextTable.h"
#include "core/Error.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/Session.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

namespace inertialab::cli {

int runSync(const SyncOptions& options)
{
    SyncParams params;
    if (options.reference) {
        const auto location = bodyLocationFromKey(*options.reference);
        if (!location) {
            throw Error("--reference must be one of " + allBodyLocationKeys() + ", not \"" +
                        *options.reference + "\".");
        }
        params.reference = *location;
    }
    const ProcessedSession processed = ProcessedSession::open(options.session, params);
    const Session& session = processed.session;
    const double rate = session.manifest().samplingRateHz;
    const SynchronizedSession& synced = processed.requireSynced();
    const SyncReport& report = synced.report;
    std::string savedTo;
    if (!options.noSave) {
        const auto file = SyncReport::pathIn(session.folder());
        saveOrHint([&] { report.save(file); });
        savedTo = file.generic_string();
    }

    if (options.json) {
        nlohmann::json out = report.toJson();
        out["session"] = session.folder().generic_string();
        out["saved_to"] = savedTo;
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    std::cout << "Session " << session.folder().generic_string() << "  reference node "
              << report.referenceId << "  common range samples " << report.commonBeginSample
              << " to " << report.commonEndSample << " ("
              << TextTable::number(
                     static_cast<double>(report.commonEndSample - report.commonBeginSample) / rate,
                     2)
              << " s)\n\n";
    TextTable table({"id", "location", "method", "delay", "delay ms", "motion start", "confidence",
                     "events", "bridged", "clock ppm"});
    TextTable zero(
        {"id", "location", "before x", "before y", "before z", "after x", "after y", "after z"});
    for (const NodeSyncReport& n : report.nodes) {
        table.addRow({std::to_string(n.id), toLabel(n.location), toKey(n.method),
                      std::to_string(n.delaySamples), TextTable::number(n.delayMs, 0),
                      n.moves ? std::to_string(n.motionStartSample) : std::string("-"),
                      TextTable::number(n.confidence, 2),
                      std::to_string(n.eventsMatched) + "/" + std::to_string(n.eventsCompared),
                      std::to_string(n.bridgedSamples),
                      n.clockPpm ? TextTable::number(*n.clockPpm, 0) : "-"});
        const Eigen::Vector3d b = n.zeroError.before * kDegPerRad;
        const Eigen::Vector3d a = n.zeroError.after * kDegPerRad;
        zero.addRow({std::to_string(n.id), toLabel(n.location), TextTable::number(b.x(), 3),
                     TextTable::number(b.y(), 3), TextTable::number(b.z(), 3),
                     TextTable::number(a.x(), 3), TextTable::number(a.y(), 3),
                     TextTable::number(a.z(), 3)});
    }
    table.print(std::cout);
    std::cout << "\nZero error, mean gyro rate at rest (deg/s), before and after compensation "
                 "(thesis Table 6.1):\n";
    zero.print(std::cout);
    for (const NodeSyncReport& n : report.nodes) {
        for (const std::string& w : n.warnings) {
            std::cout << "warning: node " << n.id << " (" << toLabel(n.location) << "): " << w
                      << '\n';
        }
    }
    if (!savedTo.empty()) {
        std::cout << "\nSaved " << savedTo << '\n';
    }
    return 0;
}

void addSyncCommand(CLI::App& app, Runner& selected)
{
    auto sync = std::make_shared<SyncOptions>();
    auto* syncCmd = app.add_subcommand(
        "sync", "Synchronize a session's nodes and remove their zero error (thesis 6.1)");
    syncCmd->add_option("SESSION", sync->session, "Session folder (or its session.json)")
        ->required();
    syncCmd->add_option("--reference", sync->reference,
                        "Location of the reference node, e.g. waist (the default), back");
    syncCmd->add_flag("--no-save", sync->noSave,
                      "Do not keep the report in SESSION/processing/sync.json");
    syncCmd->add_flag("--json", sync->json, "Print a JSON object (docs/cli.md)");
    syncCmd->callback([sync, &selected] { selected = [sync] { return runSync(*sync); }; });
}

} // namespace inertialab::cli
