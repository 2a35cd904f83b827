#include "app/cli/Commands.h"
#include "app/cli/TextTable.h"
#include "core/analysis/RecordingInspection.h"
#include "core/session/Session.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace inertialab::cli {

int runInspect(const InspectOptions& options)
{
    const Session session = Session::open(options.session);
    const SessionManifest& m = session.manifest();
    static constexpr const char* kChannelKeys[6] = {"accel_x", "accel_y", "accel_z",
                                                    "gyro_x",  "gyro_y",  "gyro_z"};

    nlohmann::json nodes = nlohmann::json::array();
    TextTable table({"id", "location", "file", "format", "samples", "duration", "rate Hz", "gaps",
                     "missing", "clipped", "calibration"});
    for (const SessionNode& node : session.nodes()) {
        const RecordingInspection r = RecordingInspection::of(node.recording);
        nlohmann::json gaps = nlohmann::json::array();
        for (const CounterGap& g : r.gaps) {
            gaps.push_back({{"after_sample", g.afterSample},
                            {"missing_samples", g.missingSamples},
                            {"duration_s", toSeconds(g.duration)}});
        }
        nlohmann::json clipped = nlohmann::json::object();
        for (std::size_t c = 0; c < 6; ++c) {
            clipped[kChannelKeys[c]] = r.clipped[c];
        }
        nodes.push_back({{"id", node.entry.id},
                         {"serial", node.entry.serial},
                         {"location", std::string(toKey(node.entry.location))},
                         {"file", node.entry.dataFile.generic_string()},
                         {"format", node.recording.format},
                         {"samples", r.samples},
                         {"duration_s", toSeconds(r.duration)},
                         {"rate_hz", r.measuredRateHz},
                         {"gaps", gaps},
                         {"missing_samples", r.missingSamples},
                         {"repeated_timestamps", r.repeatedTimestamps},
                         {"clipped_samples", r.clippedSamples},
                         {"cut_off_line", r.cutOffLine > 0 ? nlohmann::json(r.cutOffLine)
                                                           : nlohmann::json(nullptr)},
                         {"clipped_per_channel", clipped},
                         {"calibration",
                          {{"source", node.calibration.source},
                           // Only counts are calibrated: an export in physical units has
                           // its maker's calibration applied, and ours does not apply to it.
                           {"factory_defaults",
                            node.calibration.factoryDefaults && node.recording.raw.has_value()},
                           {"applies", node.recording.raw.has_value()}}}});
        table.addRow({std::to_string(node.entry.id), toLabel(node.entry.location),
                      node.entry.dataFile.generic_string(), node.recording.format,
                      std::to_string(r.samples), formatTime(r.duration),
                      TextTable::number(r.measuredRateHz, 2), std::to_string(r.gaps.size()),
                      std::to_string(r.missingSamples), std::to_string(r.clippedSamples),
                      !node.recording.raw                ? "in physical units"
                      : node.calibration.factoryDefaults ? "factory defaults"
                                                         : "calibrated"});
    }

    if (options.json) {
        nlohmann::json out = {{"session", session.folder().generic_string()},
                              {"subject", m.subjectId},
                              {"sampling_rate_hz", m.samplingRateHz},
                              {"nodes", nodes},
                              {"warnings", session.warnings()}};
        if (m.protocol.adl) {
            out["adl"] = *m.protocol.adl;
        }
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    std::cout << "Session " << session.folder().generic_string() << "  subject " << m.subjectId
              << "  " << m.samplingRateHz << " Hz";
    if (m.protocol.adl) {
        std::cout << "  ADL " << *m.protocol.adl;
    }
    std::cout << "\n\n";
    table.print(std::cout);
    for (const std::string& w : session.warnings()) {
        std::cout << "warning: " << w << '\n';
    }
    return 0;
}

void addInspectCommand(CLI::App& app, Runner& selected)
{
    auto inspect = std::make_shared<InspectOptions>();
    auto* inspectCmd = app.add_subcommand("inspect", "List a session's nodes with durations, "
                                                     "sample counts, timestamp gaps and clipping");
    inspectCmd->add_option("SESSION", inspect->session, "Session folder (or its session.json)")
        ->required();
    inspectCmd->add_flag("--json", inspect->json, "Print a JSON object (docs/cli.md)");
    inspectCmd->callback(
        [inspect, &selected] { selected = [inspect] { return runInspect(*inspect); }; });
}

} // namespace inertialab::cli
