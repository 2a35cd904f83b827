#include "core/io/XsensDotReader.h"

#include "core/Error.h"
#include "core/io/CsvCells.h"
#include "core/io/CsvLayout.h"
#include "core/io/GenericCsvReader.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <cmath>

namespace inertialab {
namespace {

constexpr double kSampleTimeFineWrapUs = 4294967296.0; // 2^32 us

bool isNamesRow(std::string_view line)
{
    return line.find("PacketCounter") != std::string_view::npos &&
           line.find("SampleTimeFine") != std::string_view::npos;
}

/// "DeviceTag: LeftFoot" -> "LeftFoot".
std::string valueOf(std::string_view line, std::string_view key)
{
    if (!line.starts_with(key)) {
        return {};
    }
    std::string_view rest = line.substr(key.size());
    while (!rest.empty() && (rest.front() == ':' || rest.front() == ',' || rest.front() == ' ')) {
        rest.remove_prefix(1);
    }
    while (!rest.empty() && (rest.back() == '\r' || rest.back() == ' ' || rest.back() == ',')) {
        rest.remove_suffix(1);
    }
    return std::string(rest);
}

} // namespace

int XsensDotReader::score(const std::filesystem::path&, std::string_view head) const
{
    TextFile::LineCursor cursor(head);
    for (int i = 0; i < 64 && cursor.next(); ++i) {
        if (isNamesRow(cursor.line())) {
            return 90;
        }
    }
    return 0;
}

NodeRecording XsensDotReader::read(const std::filesystem::path& file) const
{
    TextFile::requireFile(file);
    return parse(TextFile::readAll(file), file);
}

NodeRecording XsensDotReader::parse(std::string_view text, const std::filesystem::path& file)
{
    TextFile::LineCursor cursor(text);
    std::string tag;
    std::vector<std::string_view> names;
    std::size_t namesLine = 0;
    while (namesLine == 0 && cursor.lineNumber() < 1000 && cursor.next()) {
        if (isNamesRow(cursor.line())) {
            namesLine = static_cast<std::size_t>(cursor.lineNumber());
            names = csv::cells(cursor.line(), ',');
        } else if (tag.empty()) {
            tag = valueOf(cursor.line(), "DeviceTag");
        }
    }
    if (namesLine == 0) {
        throw FormatError("has no row of names with PacketCounter and SampleTimeFine in its "
                          "first 1000 lines, so it is not a Movella DOT export.",
                          file);
    }
    auto has = [&](std::string_view name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    const bool acc = has("Acc_X") && has("Acc_Y") && has("Acc_Z");
    const bool gyr = has("Gyr_X") && has("Gyr_Y") && has("Gyr_Z");
    if (!acc || !gyr) {
        const std::string what = !acc && has("FreeAcc_X")
                                     ? "FreeAcc (acceleration with gravity removed, in the earth "
                                       "frame) but not Acc_X, Acc_Y, Acc_Z"
                                 : !acc ? std::string("no Acc_X, Acc_Y, Acc_Z")
                                        : std::string("no Gyr_X, Gyr_Y, Gyr_Z");
        throw FormatError("has " + what + " (line " + std::to_string(namesLine) +
                              "); InertiaLab needs the sensor's own acceleration and angular "
                              "rate: record or export with a measurement mode that has "
                              "\"Acc\" and \"Gyr\" (Custom Mode 4 or 5, or inertial data).",
                          file);
    }
    CsvLayout layout;
    layout.delimiter = ',';
    layout.headerLine = namesLine;
    layout.time = CsvColumn{"SampleTimeFine", 0};
    layout.timeUnit = CsvTimeUnit::Microseconds;
    layout.timeWrap = kSampleTimeFineWrapUs;
    layout.acc = {CsvColumn{"Acc_X", 0}, CsvColumn{"Acc_Y", 0}, CsvColumn{"Acc_Z", 0}};
    layout.gyr = {CsvColumn{"Gyr_X", 0}, CsvColumn{"Gyr_Y", 0}, CsvColumn{"Gyr_Z", 0}};
    layout.accUnit = CsvAccelUnit::MetresPerSecondSquared;
    layout.gyrUnit = CsvGyroUnit::DegreesPerSecond;
    NodeRecording r = GenericCsvReader::parse(text, file, layout);
    r.format = "Movella DOT CSV";
    r.label = tag.empty() ? file.stem().string() : tag;
    // Synced DOT sensors (the DOT app syncs a set before it records) share SampleTimeFine: it
    // aligns them, and the motion starts cross-check it (a warning when they disagree, as for
    // sensors that were not synced).
    TextFile::LineCursor first(text);
    while (first.lineNumber() < static_cast<std::int64_t>(namesLine) && first.next()) {
    }
    const auto column = static_cast<std::size_t>(
        std::find(names.begin(), names.end(), "SampleTimeFine") - names.begin());
    double us = 0.0;
    while (first.next()) {
        const auto cells = csv::cells(first.line(), ',');
        if (cells.size() > column && csv::number(cells[column], false, us)) {
            break;
        }
    }
    r.clockStartNs = std::max<std::int64_t>(1, std::llround(us * 1e3)); // 0 means "none"
    r.clockWrapNs = std::llround(kSampleTimeFineWrapUs * 1e3);
    return r;
}

} // namespace inertialab
