#include "core/simulate/GroundTruth.h"

#include "core/Error.h"
#include "core/io/JsonInteger.h"
#include "core/io/JsonText.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace inertialab {

namespace {

// One CSV line of exactly `count` finite numbers into `values`; FormatError naming the line
// otherwise.
void readNumbers(std::string_view line, double* values, std::size_t count,
                 const std::filesystem::path& file, std::int64_t lineNumber)
{
    std::size_t column = 0;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    while (column < count) {
        const auto [next, ec] = std::from_chars(p, end, values[column]);
        if (ec != std::errc() || (next != end && *next != ',')) {
            throw FormatError("value " + std::to_string(column + 1) +
                                  " is not a number; expected " + std::to_string(count) +
                                  " numbers.",
                              file, lineNumber, Error::Where::Line);
        }
        ++column;
        p = next == end ? end : next + 1;
        if (next == end) {
            break;
        }
    }
    if (column != count || p != end) {
        throw FormatError("expected " + std::to_string(count) + " values.", file, lineNumber,
                          Error::Where::Line);
    }
}

std::filesystem::path truthFolder(const std::filesystem::path& session)
{
    return session / "ground_truth";
}

Eigen::Quaterniond quaternionFrom(const nlohmann::json& wxyz, const std::filesystem::path& file,
                                  int id)
{
    if (!wxyz.is_array() || wxyz.size() != 4) {
        throw FormatError("node " + std::to_string(id) +
                              ": mount_rotation_wxyz should be four numbers (w, x, y, z).",
                          file);
    }
    return Eigen::Quaterniond(wxyz[0].get<double>(), wxyz[1].get<double>(), wxyz[2].get<double>(),
                              wxyz[3].get<double>())
        .normalized();
}

} // namespace

Eigen::Quaterniond GroundTruth::segmentAt(Segment s, double timeS) const
{
    const double x = std::clamp(timeS * rateHz_, 0.0, static_cast<double>(frames() - 1));
    const auto f = static_cast<std::size_t>(x);
    if (f + 1 >= frames()) {
        return segment(s, frames() - 1);
    }
    return segment(s, f).slerp(x - static_cast<double>(f), segment(s, f + 1));
}

bool GroundTruth::existsIn(const std::filesystem::path& sessionFolder)
{
    return std::filesystem::is_regular_file(truthFolder(sessionFolder) / "truth.json");
}

const GroundTruthNode* GroundTruth::node(int id) const
{
    for (const GroundTruthNode& n : nodes_) {
        if (n.id == id) {
            return &n;
        }
    }
    return nullptr;
}

GroundTruth GroundTruth::load(const std::filesystem::path& sessionFolder)
{
    GroundTruth truth;
    const std::filesystem::path jsonFile = truthFolder(sessionFolder) / "truth.json";
    const nlohmann::json j = JsonText::load(jsonFile);
    std::size_t expectedFrames = 0;
    try {
        expectedFrames = jsonInteger<std::size_t>(j.at("frames"), "frames", jsonFile);
        truth.rateHz_ = j.at("rate_hz").get<double>();
        if (!(truth.rateHz_ > 0.0) || !std::isfinite(truth.rateHz_)) {
            throw FormatError("rate_hz should be a positive number of frames per second.",
                              jsonFile);
        }
        for (const nlohmann::json& n : j.at("nodes")) {
            GroundTruthNode node;
            node.id = jsonInteger<int>(n.at("id"), "a node's id", jsonFile);
            const auto location = bodyLocationFromKey(n.at("location").get<std::string>());
            const auto segment = segmentFromKey(n.at("segment").get<std::string>());
            if (!location || !segment) {
                throw FormatError("node " + std::to_string(node.id) +
                                      " has an unknown location or segment.",
                                  jsonFile);
            }
            node.location = *location;
            node.segment = *segment;
            node.startTimeS = n.at("start_time_s").get<double>();
            node.clockPpm = n.value("clock_ppm", 0.0);
            node.mountRotation = quaternionFrom(n.at("mount_rotation_wxyz"), jsonFile, node.id);
            truth.nodes_.push_back(node);
        }
        for (const nlohmann::json& p : j.value("phases", nlohmann::json::array())) {
            truth.phases_.push_back({p.at("label").get<std::string>(),
                                     p.at("begin_s").get<double>(), p.at("end_s").get<double>()});
        }
    } catch (const nlohmann::json::exception& e) {
        throw FormatError(std::string("not a ground-truth file as the simulator writes it (") +
                              e.what() + ").",
                          jsonFile);
    }

    // segments.csv: frame, time_ns, then w x y z per segment in kAllSegments order. Files from
    // before the hands stop at the left foot; their hands are taken as their forearms.
    const std::filesystem::path csvFile = truthFolder(sessionFolder) / "segments.csv";
    const std::string text = TextFile::readAll(csvFile);
    TextFile::LineCursor lines(text);
    constexpr std::size_t kHandlessSegments = index(Segment::RightHand);
    static_assert(kHandlessSegments + 2 == kSegmentCount, "the hands are the last two segments");
    std::string expected = "frame,time_ns";
    std::string handless;
    for (Segment s : kAllSegments) {
        if (index(s) == kHandlessSegments) {
            handless = expected;
        }
        for (const char* c : {"qw", "qx", "qy", "qz"}) {
            expected.append(",").append(toKey(s)).append("_").append(c);
        }
    }
    if (!lines.next() || (lines.line() != expected && lines.line() != handless)) {
        throw FormatError("the header should be \"frame,time_ns,pelvis_qw,...\" with w, x, y, z "
                          "for every segment (or for all but the hands, as older files have).",
                          csvFile, 1, Error::Where::Line);
    }
    const std::size_t segmentsInFile = lines.line() == expected ? kSegmentCount : kHandlessSegments;
    const std::size_t columns = 2 + 4 * segmentsInFile;
    double values[2 + 4 * kSegmentCount];
    while (lines.next()) {
        const std::string_view line = lines.line();
        if (line.empty()) {
            continue;
        }
        readNumbers(line, values, columns, csvFile, lines.lineNumber());
        for (std::size_t i = 0; i < columns; ++i) {
            if (!std::isfinite(values[i])) {
                throw FormatError("every value should be a finite number.", csvFile,
                                  lines.lineNumber(), Error::Where::Line);
            }
        }
        if (values[0] != static_cast<double>(truth.frames())) {
            throw FormatError("frames should count up from 0 without gaps; expected frame " +
                                  std::to_string(truth.frames()) + ".",
                              csvFile, lines.lineNumber(), Error::Where::Line);
        }
        const std::size_t first = truth.segments_.size();
        for (std::size_t s = 0; s < segmentsInFile; ++s) {
            const double* q = values + 2 + 4 * s;
            const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
            if (std::abs(quat.norm() - 1.0) > 1e-3) {
                throw FormatError(std::string(toKey(kAllSegments[s])) +
                                      " is not a unit quaternion (w, x, y, z).",
                                  csvFile, lines.lineNumber(), Error::Where::Line);
            }
            truth.segments_.push_back(quat.normalized());
        }
        if (segmentsInFile == kHandlessSegments) {
            truth.segments_.push_back(truth.segments_[first + index(Segment::RightLowerArm)]);
            truth.segments_.push_back(truth.segments_[first + index(Segment::LeftLowerArm)]);
        }
    }
    if (truth.frames() != expectedFrames) {
        throw FormatError("the file has " + std::to_string(truth.frames()) +
                              " frames but truth.json says " + std::to_string(expectedFrames) +
                              "; it was cut short or does not belong to this session.",
                          csvFile);
    }
    truth.loadRoots(truthFolder(sessionFolder) / "joints.csv");
    return truth;
}

void GroundTruth::loadRoots(const std::filesystem::path& csvFile)
{
    // joints.csv: frame, time_ns, then x y z per point; the hip centre comes first.
    if (!std::filesystem::exists(csvFile)) {
        return;
    }
    const std::string text = TextFile::readAll(csvFile);
    TextFile::LineCursor lines(text);
    constexpr std::string_view kHead = "frame,time_ns,hip_centre_x,hip_centre_y,hip_centre_z";
    if (!lines.next() || lines.line().substr(0, kHead.size()) != kHead) {
        throw FormatError("the header should start \"" + std::string(kHead) + "\".", csvFile, 1,
                          Error::Where::Line);
    }
    const auto columns =
        static_cast<std::size_t>(std::count(lines.line().begin(), lines.line().end(), ',')) + 1;
    std::vector<double> values(columns);
    std::vector<Eigen::Vector3d> roots;
    while (lines.next()) {
        if (lines.line().empty()) {
            continue;
        }
        readNumbers(lines.line(), values.data(), columns, csvFile, lines.lineNumber());
        roots.emplace_back(values[2], values[3], values[4]);
    }
    if (roots.size() != frames()) {
        throw FormatError("the file has " + std::to_string(roots.size()) +
                              " frames but segments.csv has " + std::to_string(frames()) + ".",
                          csvFile);
    }
    roots_ = std::move(roots);
}

Eigen::Vector3d GroundTruth::rootAt(double timeS) const
{
    if (roots_.empty()) {
        return Eigen::Vector3d::Zero();
    }
    const double f = std::clamp(timeS * rateHz_, 0.0, static_cast<double>(roots_.size() - 1));
    const auto i = static_cast<std::size_t>(f);
    const std::size_t j = std::min(i + 1, roots_.size() - 1);
    const double w = f - static_cast<double>(i);
    return (1.0 - w) * roots_[i] + w * roots_[j];
}

} // namespace inertialab
