#include "core/sync/SyncReport.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/JsonInteger.h"
#include "core/io/JsonText.h"
#include "core/session/ProcessingFolder.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

namespace inertialab {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

nlohmann::json degS(const Eigen::Vector3d& radS)
{
    return {radS.x() * kDegPerRad, radS.y() * kDegPerRad, radS.z() * kDegPerRad};
}

Eigen::Vector3d radS(const nlohmann::json& degS)
{
    return Eigen::Vector3d(degS.at(0).get<double>(), degS.at(1).get<double>(),
                           degS.at(2).get<double>()) /
           kDegPerRad;
}

} // namespace

std::string toKey(SyncMethod method)
{
    switch (method) {
    case SyncMethod::Reference: return "reference";
    case SyncMethod::Timestamps: return "timestamps";
    case SyncMethod::Correlation: return "correlation";
    case SyncMethod::SharedClock: return "shared_clock";
    case SyncMethod::Unverified: return "unverified";
    }
    return "unknown";
}

std::vector<std::string> SyncReport::warningLines() const
{
    std::vector<std::string> out;
    for (const NodeSyncReport& n : nodes) {
        for (const std::string& w : n.warnings) {
            out.push_back("node " + std::to_string(n.id) + " (" + toLabel(n.location) + ", " +
                          n.file + "): " + w);
        }
    }
    return out;
}

nlohmann::json SyncReport::toJson() const
{
    nlohmann::json nodesJson = nlohmann::json::array();
    for (const NodeSyncReport& n : nodes) {
        nlohmann::json gaps = nlohmann::json::array();
        for (const CounterGap& g : n.gaps) {
            gaps.push_back(
                {{"after_sample", g.afterSample}, {"missing_samples", g.missingSamples}});
        }
        nodesJson.push_back({
            {"id", n.id},
            {"location", std::string(toKey(n.location))},
            {"file", n.file},
            {"method", toKey(n.method)},
            {"delay_samples", n.delaySamples},
            {"delay_ms", n.delayMs},
            {"motion_start_sample",
             n.moves ? nlohmann::json(n.motionStartSample) : nlohmann::json(nullptr)},
            {"confidence", n.confidence},
            {"events_matched", n.eventsMatched},
            {"events_compared", n.eventsCompared},
            {"gaps", gaps},
            {"bridged_samples", n.bridgedSamples},
            {"clock_ppm", n.clockPpm ? nlohmann::json(*n.clockPpm) : nlohmann::json(nullptr)},
            {"resampled", n.resampled},
            {"zero_error",
             {{"window", {n.zeroError.windowBegin, n.zeroError.windowEnd}},
              {"check", {n.zeroError.checkBegin, n.zeroError.checkEnd}},
              {"offset_deg_s", degS(n.zeroError.offset)},
              {"before_deg_s", degS(n.zeroError.before)},
              {"after_deg_s", degS(n.zeroError.after)},
              {"quiet_s", n.zeroError.quietS},
              {"uncertainty_deg_s", n.zeroError.uncertaintyDegS},
              {"measured", n.zeroError.measured}}},
            {"warnings", n.warnings},
        });
    }
    return {{"schema", 1},
            {"reference_id", referenceId},
            {"rate_hz", rateHz},
            {"common_begin_sample", commonBeginSample},
            {"common_end_sample", commonEndSample},
            {"nodes", nodesJson}};
}

namespace {

/// fromJson knows no file: load() names it.
template <typename T> T whole(const nlohmann::json& value, const std::string& what)
{
    return jsonInteger<T>(value, what, {});
}

} // namespace

SyncReport SyncReport::fromJson(const nlohmann::json& json)
{
    try {
        SyncReport r;
        if (whole<int>(json.at("schema"), "schema") != 1) {
            throw Error("the synchronization report has schema " + json.at("schema").dump() +
                        ", expected 1.");
        }
        r.referenceId = whole<int>(json.at("reference_id"), "reference_id");
        r.rateHz = json.at("rate_hz").get<double>();
        r.commonBeginSample =
            whole<std::int64_t>(json.at("common_begin_sample"), "common_begin_sample");
        r.commonEndSample = whole<std::int64_t>(json.at("common_end_sample"), "common_end_sample");
        for (const nlohmann::json& j : json.at("nodes")) {
            NodeSyncReport n;
            n.id = whole<int>(j.at("id"), "a node's id");
            const auto location = bodyLocationFromKey(j.at("location").get<std::string>());
            if (!location) {
                throw Error("unknown location \"" + j.at("location").get<std::string>() + "\".");
            }
            n.location = *location;
            n.file = j.at("file").get<std::string>();
            const std::string method = j.at("method").get<std::string>();
            n.method = method == "reference"      ? SyncMethod::Reference
                       : method == "correlation"  ? SyncMethod::Correlation
                       : method == "shared_clock" ? SyncMethod::SharedClock
                       : method == "unverified"   ? SyncMethod::Unverified
                                                  : SyncMethod::Timestamps;
            n.delaySamples = whole<std::int64_t>(j.at("delay_samples"), "delay_samples");
            n.delayMs = j.at("delay_ms").get<double>();
            n.moves = !j.at("motion_start_sample").is_null();
            n.motionStartSample =
                n.moves ? whole<std::size_t>(j.at("motion_start_sample"), "motion_start_sample")
                        : 0;
            n.confidence = j.at("confidence").get<double>();
            n.eventsMatched = whole<std::size_t>(j.at("events_matched"), "events_matched");
            n.eventsCompared = whole<std::size_t>(j.at("events_compared"), "events_compared");
            for (const nlohmann::json& g : j.at("gaps")) {
                n.gaps.push_back(
                    {whole<std::size_t>(g.at("after_sample"), "a gap's after_sample"),
                     whole<std::int64_t>(g.at("missing_samples"), "a gap's missing_samples"), 0});
            }
            n.bridgedSamples = whole<std::size_t>(j.at("bridged_samples"), "bridged_samples");
            if (!j.at("clock_ppm").is_null()) {
                n.clockPpm = j.at("clock_ppm").get<double>();
            }
            n.resampled = j.at("resampled").get<bool>();
            const nlohmann::json& z = j.at("zero_error");
            n.zeroError.windowBegin = whole<std::size_t>(z.at("window").at(0), "window");
            n.zeroError.windowEnd = whole<std::size_t>(z.at("window").at(1), "window");
            n.zeroError.checkBegin = whole<std::size_t>(z.at("check").at(0), "check");
            n.zeroError.checkEnd = whole<std::size_t>(z.at("check").at(1), "check");
            n.zeroError.offset = radS(z.at("offset_deg_s"));
            n.zeroError.before = radS(z.at("before_deg_s"));
            n.zeroError.after = radS(z.at("after_deg_s"));
            // Reports written before issue 19 lack these three.
            n.zeroError.quietS = z.value("quiet_s", 0.0);
            n.zeroError.uncertaintyDegS = z.value("uncertainty_deg_s", 0.0);
            n.zeroError.measured = z.value("measured", true);
            n.warnings = j.at("warnings").get<std::vector<std::string>>();
            r.nodes.push_back(std::move(n));
        }
        return r;
    } catch (const nlohmann::json::exception& e) {
        throw Error(std::string("the synchronization report is not as expected: ") + e.what());
    }
}

std::filesystem::path SyncReport::pathIn(const std::filesystem::path& sessionFolder)
{
    return ProcessingFolder::syncReport(sessionFolder);
}

void SyncReport::save(const std::filesystem::path& file) const
{
    ProcessingFolder::refuseLinks(file);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) {
        throw Error("cannot create the folder " + file.parent_path().string() + ": " +
                        ec.message() + ".",
                    file);
    }
    AtomicFile::write(file, toJson().dump(2) + "\n");
}

SyncReport SyncReport::load(const std::filesystem::path& file)
{
    try {
        return fromJson(JsonText::load(file));
    } catch (const Error& e) {
        throw Error(e.sentence(), file, e.position(), e.where());
    }
}

} // namespace inertialab
