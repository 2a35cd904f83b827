#include "core/session/SessionManifest.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/io/JsonText.h"
#include "core/io/TextFile.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace inertialab {
namespace {

using nlohmann::json;

/// Reads manifest fields with messages that name the key path, e.g. "nodes[2].location".
class FieldReader {
public:
    FieldReader(const json& object, std::string path, const std::filesystem::path& file)
        : object_(object)
        , path_(std::move(path))
        , file_(file)
    {
        if (!object_.is_object()) {
            fail("'" + path_ + "' must be a JSON object.");
        }
    }

    [[noreturn]] void fail(const std::string& sentence) const
    {
        throw SessionError(sentence, file_);
    }

    std::string keyPath(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

    bool has(const char* key) const { return object_.contains(key) && !object_[key].is_null(); }

    const json& required(const char* key) const
    {
        if (!has(key)) {
            fail("the manifest has no '" + keyPath(key) + "'.");
        }
        return object_[key];
    }

    std::string string(const char* key, bool isRequired, std::string fallback = {}) const
    {
        if (!has(key)) {
            if (isRequired) {
                required(key);
            }
            return fallback;
        }
        if (!object_[key].is_string()) {
            fail("'" + keyPath(key) + "' must be a string.");
        }
        std::string text = object_[key].get<std::string>();
        if (text.find('\0') != std::string::npos) {
            // A file name would end at it ("node6.csv\u0000.txt" opened node6.csv).
            fail("'" + keyPath(key) + "' holds a NUL character (\\u0000).");
        }
        return text;
    }

    double number(const char* key, double fallback, double min, double max) const
    {
        if (!has(key)) {
            return fallback;
        }
        if (!object_[key].is_number()) {
            fail("'" + keyPath(key) + "' must be a number.");
        }
        const double v = object_[key].get<double>();
        if (!(v >= min && v <= max)) {
            fail("'" + keyPath(key) + "' is " + object_[key].dump() + "; expected a value from " +
                 trimmed(min) + " to " + trimmed(max) + ".");
        }
        return v;
    }

    int integer(const char* key, bool isRequired, int fallback, int min, int max) const
    {
        if (!has(key)) {
            if (isRequired) {
                required(key);
            }
            return fallback;
        }
        if (!object_[key].is_number_integer()) {
            fail("'" + keyPath(key) + "' must be a whole number.");
        }
        const auto v = object_[key].get<long long>();
        if (v < min || v > max) {
            fail("'" + keyPath(key) + "' is " + std::to_string(v) + "; expected " +
                 std::to_string(min) + " to " + std::to_string(max) + ".");
        }
        return static_cast<int>(v);
    }

    /// A path relative to the session folder that stays inside it.
    std::filesystem::path relativePath(const char* key) const
    {
        const std::string text = string(key, true);
        const std::filesystem::path p(text);
        if (text.empty()) {
            fail("'" + keyPath(key) +
                 "' is empty; expected a file path inside the session folder.");
        }
        if (p.is_absolute()) {
            fail("'" + keyPath(key) + "' is the absolute path '" + text +
                 "'; paths in a session are relative to its folder.");
        }
        std::filesystem::path normal = p.lexically_normal();
        if (normal.empty() || *normal.begin() == "..") {
            fail("'" + keyPath(key) + "' ('" + text +
                 "') leaves the session folder; a session may only refer to files inside it.");
        }
        return normal;
    }

private:
    static std::string trimmed(double v)
    {
        std::string s = std::to_string(v);
        s.erase(s.find_last_not_of('0') + 1);
        if (!s.empty() && s.back() == '.') {
            s.pop_back();
        }
        return s;
    }

    const json& object_;
    std::string path_;
    const std::filesystem::path& file_;
};

constexpr double kMaxSegmentCm = 250.0;

} // namespace

SessionManifest SessionManifest::load(const std::filesystem::path& file)
{
    return parse(TextFile::readAll(file), file);
}

SessionManifest SessionManifest::parse(std::string_view text, const std::filesystem::path& file)
{
    const json root = JsonText::parse(text, file);
    const FieldReader top(root, "", file);
    if (!top.has("schema_version")) {
        top.fail("the manifest has no 'schema_version'; expected " +
                 std::to_string(kSchemaVersion) + ".");
    }
    if (!root["schema_version"].is_number_integer() ||
        root["schema_version"].get<long long>() != kSchemaVersion) {
        top.fail("the manifest's schema_version is " + root["schema_version"].dump() +
                 ", but this InertiaLab reads version " + std::to_string(kSchemaVersion) +
                 "; open it with a matching InertiaLab or convert it.");
    }

    SessionManifest m;
    m.samplingRateHz = top.number("sampling_rate_hz", 50.0, 1.0, 10000.0);

    const FieldReader subject(top.required("subject"), "subject", file);
    m.subjectId = subject.string("id", true);
    if (subject.has("segment_lengths_cm")) {
        const FieldReader lengths(root["subject"]["segment_lengths_cm"],
                                  "subject.segment_lengths_cm", file);
        for (const SegmentLengths::Field& k : SegmentLengths::fields()) {
            const double defaultCm = m.segmentLengths.*k.member * 100.0;
            m.segmentLengths.*k.member =
                lengths.number(k.key, defaultCm, 0.1, kMaxSegmentCm) / 100.0;
        }
    }

    if (top.has("protocol")) {
        const FieldReader p(root["protocol"], "protocol", file);
        if (p.has("adl")) {
            m.protocol.adl = p.integer("adl", false, 0, 1, 10);
        }
        m.protocol.description = p.string("description", false);
        m.protocol.nodeStartStillS = p.number("node_start_still_s", 5.0, 0.0, 3600.0);
        m.protocol.zeroErrorStillS = p.number("zero_error_still_s", 5.0, 0.0, 3600.0);
        m.protocol.repetitions = p.integer("repetitions", false, 5, 0, 1000);
        m.protocol.restBetweenS = p.number("rest_between_s", 5.0, 0.0, 3600.0);
    }

    const json& nodes = top.required("nodes");
    if (!nodes.is_array() || nodes.empty()) {
        top.fail("'nodes' must be a non-empty array of node objects.");
    }
    std::set<int> ids;
    std::set<std::pair<std::filesystem::path, std::string>> dataFiles;
    std::map<Segment, ManifestNode> places; // the node on each segment: one a segment
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const FieldReader n(nodes[i], "nodes[" + std::to_string(i) + "]", file);
        ManifestNode node;
        node.id = n.integer("id", true, 0, 0, 1'000'000);
        if (!ids.insert(node.id).second) {
            n.fail("node id " + std::to_string(node.id) + " appears more than once in 'nodes'; " +
                   "every node needs its own id.");
        }
        node.serial = n.string("serial", false);
        const std::string location = n.string("location", true);
        const auto parsed = bodyLocationFromKey(location);
        if (!parsed) {
            n.fail("'" + n.keyPath("location") + "' is '" + location + "'; expected one of " +
                   allBodyLocationKeys() + ".");
        }
        node.location = *parsed;
        // The body step follows one node per segment: a second node on a segment would be
        // silently left out or fought over.
        const Segment segment = NodePlacement::segmentOf(node.location);
        if (const auto [at, isNew] = places.emplace(segment, node); !isNew) {
            const ManifestNode& first = at->second;
            if (first.location == node.location) {
                n.fail("nodes " + std::to_string(first.id) + " and " + std::to_string(node.id) +
                       " are both at the '" + location + "'; each place on the body takes one " +
                       "node.");
            }
            n.fail("nodes " + std::to_string(first.id) + " ('" +
                   std::string(toKey(first.location)) + "') and " + std::to_string(node.id) +
                   " ('" + location + "') are both on the " + std::string(toKey(segment)) +
                   "; each body segment takes one node, which drives it.");
        }
        node.dataFile = n.relativePath("data");
        node.sensor = n.string("sensor", false);
        if (!dataFiles.insert({node.dataFile, node.sensor}).second) {
            n.fail(node.sensor.empty()
                       ? "'" + n.keyPath("data") + "' names the same file as another node."
                       : "'" + n.keyPath("sensor") + "' names the same sensor of " +
                             node.dataFile.generic_string() + " as another node.");
        }
        if (n.has("calibration")) {
            node.calibrationFile = n.relativePath("calibration");
        }
        if (n.has("csv")) {
            node.csvLayout = CsvLayout::fromJson(nodes[i]["csv"], file, n.keyPath("csv"));
        }
        m.nodes.push_back(std::move(node));
    }

    if (top.has("videos")) {
        const json& videos = root["videos"];
        if (!videos.is_array()) {
            top.fail("'videos' must be an array.");
        }
        for (std::size_t i = 0; i < videos.size(); ++i) {
            const FieldReader v(videos[i], "videos[" + std::to_string(i) + "]", file);
            ManifestVideo video;
            video.view = v.string("view", false);
            video.file = v.relativePath("file");
            video.offset = static_cast<TimeNs>(
                std::llround(v.number("offset_s", 0.0, -86400.0, 86400.0) * 1e9));
            m.videos.push_back(std::move(video));
        }
    }
    if (top.has("annotations")) {
        m.annotationsFile = top.relativePath("annotations");
    }
    return m;
}

nlohmann::json SessionManifest::toJson() const
{
    json lengths = json::object();
    for (const SegmentLengths::Field& k : SegmentLengths::fields()) {
        lengths[k.key] = segmentLengths.*k.member * 100.0;
    }
    json nodeArray = json::array();
    for (const ManifestNode& n : nodes) {
        json node = {{"id", n.id},
                     {"serial", n.serial},
                     {"location", std::string(toKey(n.location))},
                     {"data", n.dataFile.generic_string()}};
        if (n.calibrationFile) {
            node["calibration"] = n.calibrationFile->generic_string();
        }
        if (!n.sensor.empty()) {
            node["sensor"] = n.sensor;
        }
        if (n.csvLayout) {
            node["csv"] = n.csvLayout->toJson();
        }
        nodeArray.push_back(node);
    }
    json protocolJson = {{"description", protocol.description},
                         {"node_start_still_s", protocol.nodeStartStillS},
                         {"zero_error_still_s", protocol.zeroErrorStillS},
                         {"repetitions", protocol.repetitions},
                         {"rest_between_s", protocol.restBetweenS}};
    if (protocol.adl) {
        protocolJson["adl"] = *protocol.adl;
    }
    json root = {{"schema_version", kSchemaVersion},
                 {"subject", {{"id", subjectId}, {"segment_lengths_cm", lengths}}},
                 {"sampling_rate_hz", samplingRateHz},
                 {"protocol", protocolJson},
                 {"nodes", nodeArray}};
    if (!videos.empty()) {
        json videoArray = json::array();
        for (const ManifestVideo& v : videos) {
            videoArray.push_back({{"view", v.view},
                                  {"file", v.file.generic_string()},
                                  {"offset_s", toSeconds(v.offset)}});
        }
        root["videos"] = videoArray;
    }
    if (annotationsFile) {
        root["annotations"] = annotationsFile->generic_string();
    }
    return root;
}

const ManifestNode* SessionManifest::findNode(int id) const
{
    for (const ManifestNode& n : nodes) {
        if (n.id == id) {
            return &n;
        }
    }
    return nullptr;
}

} // namespace inertialab
