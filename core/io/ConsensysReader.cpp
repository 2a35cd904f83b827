#include "core/io/ConsensysReader.h"

#include "core/Error.h"
#include "core/io/CsvCells.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace inertialab {
namespace {

bool endsWith(std::string_view s, std::string_view suffix)
{
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

/// Exact decimal milliseconds -> ns ("1600000000019.531" -> ...019531000): a double would lose
/// ~10 ns at Unix-epoch magnitudes. Returns false for anything but [-]digits[.digits].
bool parseMillisToNs(std::string_view text, std::int64_t& ns)
{
    bool negative = false;
    if (!text.empty() && text.front() == '-') {
        negative = true;
        text.remove_prefix(1);
    }
    const std::size_t dot = text.find('.');
    const std::string_view whole = text.substr(0, dot);
    std::string_view fraction =
        dot == std::string_view::npos ? std::string_view{} : text.substr(dot + 1);
    std::int64_t ms = 0;
    auto [p, ec] = std::from_chars(whole.data(), whole.data() + whole.size(), ms);
    if (whole.empty() || ec != std::errc() || p != whole.data() + whole.size() ||
        ms > INT64_MAX / 1'000'000 - 1) {
        return false;
    }
    std::int64_t sub = 0;
    std::int64_t scale = 100'000; // ns per first fractional digit
    for (const char c : fraction) {
        if (c < '0' || c > '9') {
            return false;
        }
        sub += (c - '0') * scale;
        scale /= 10;
    }
    ns = ms * 1'000'000 + sub;
    if (negative) {
        ns = -ns;
    }
    return true;
}

struct Column {
    std::string_view suffix;
    std::string_view unit;
    std::size_t index = 0;
};

} // namespace

int ConsensysReader::score(const std::filesystem::path& /*file*/, std::string_view head) const
{
    const std::string_view firstLine = head.substr(0, head.find('\n'));
    return firstLine.find("sep=\t") != std::string_view::npos ? 100 : 0;
}

NodeRecording ConsensysReader::read(const std::filesystem::path& file) const
{
    return parse(TextFile::readAll(file), file);
}

NodeRecording ConsensysReader::parse(std::string_view text, const std::filesystem::path& file)
{
    TextFile::LineCursor cursor(text);
    if (!cursor.next() || cursor.line().find("sep=\t") == std::string_view::npos) {
        throw FormatError("expected a Consensys export starting with the line \"sep=<tab>\".", file,
                          1, Error::Where::Line);
    }
    if (!cursor.next()) {
        throw FormatError("the export ends before its row of column names.", file, 2,
                          Error::Where::Line);
    }
    std::array<Column, 7> columns = {{{"_Timestamp_Unix_CAL", "ms"},
                                      {"_Accel_LN_X_CAL", "m/(s^2)"},
                                      {"_Accel_LN_Y_CAL", "m/(s^2)"},
                                      {"_Accel_LN_Z_CAL", "m/(s^2)"},
                                      {"_Gyro_X_CAL", "deg/s"},
                                      {"_Gyro_Y_CAL", "deg/s"},
                                      {"_Gyro_Z_CAL", "deg/s"}}};
    const std::vector<std::string_view> names = csv::cells(cursor.line(), '\t');
    for (Column& column : columns) {
        auto it = std::find_if(names.begin(), names.end(),
                               [&](std::string_view n) { return endsWith(n, column.suffix); });
        if (it == names.end()) {
            throw FormatError("no column named '<device>" + std::string(column.suffix) +
                                  "' in the row of column names; InertiaLab needs the Unix time "
                                  "stamp, the low-noise accelerometer and the gyroscope.",
                              file, cursor.lineNumber(), Error::Where::Line);
        }
        column.index = static_cast<std::size_t>(it - names.begin());
    }
    if (!cursor.next()) {
        throw FormatError("the export ends before its row of units.", file, 3, Error::Where::Line);
    }
    const std::vector<std::string_view> units = csv::cells(cursor.line(), '\t');
    for (const Column& column : columns) {
        const std::string_view unit = column.index < units.size() ? units[column.index] : "";
        if (unit != column.unit) {
            throw FormatError("the column '" + std::string(names[column.index]) +
                                  "' has the unit '" + std::string(unit) + "'; expected '" +
                                  std::string(column.unit) + "'.",
                              file, cursor.lineNumber(), Error::Where::Line);
        }
    }

    NodeRecording recording;
    recording.file = file;
    recording.format = "Shimmer Consensys export";
    recording.fileUnits = "m/s^2, deg/s";
    CalibratedStream stream;
    stream.reserve(text.size() / 120 + 16);
    std::int64_t firstNs = 0;
    constexpr double kRadPerDeg = std::numbers::pi / 180.0;
    while (cursor.next()) {
        if (cursor.line().empty()) {
            continue;
        }
        const std::vector<std::string_view> cells = csv::cells(cursor.line(), '\t');
        // (Consensys ends every row with a tab: one without it was cut, if mid-number.)
        if (cursor.lineUnterminated() && stream.size() > 0 &&
            (cells.size() < names.size() || cursor.line().back() != '\t')) {
            // The export ends mid-row (the recording was cut off): the rows before are whole.
            recording.cutOffLine = cursor.lineNumber();
            break;
        }
        std::array<double, 7> v{};
        std::int64_t unixNs = 0;
        for (std::size_t i = 0; i < columns.size(); ++i) {
            const std::size_t index = columns[i].index;
            if (index >= cells.size()) {
                throw FormatError("expected at least " + std::to_string(names.size()) +
                                      " tab-separated values but found " +
                                      std::to_string(cells.size()) + ".",
                                  file, cursor.lineNumber(), Error::Where::Line);
            }
            const std::string_view cell = cells[index];
            if (i == 0 && parseMillisToNs(cell, unixNs)) {
                continue;
            }
            auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v[i]);
            if (ec != std::errc() || ptr != cell.data() + cell.size() || cell.empty() ||
                !std::isfinite(v[i]) || (i == 0 && std::abs(v[i]) > 9e12)) {
                throw FormatError("the " + std::string(names[index]) + " value '" +
                                      std::string(cell) + "' is not a number.",
                                  file, cursor.lineNumber(), Error::Where::Line);
            }
            if (i == 0) {
                unixNs = std::llround(v[0] * 1e6); // exponent notation: double precision
            }
        }
        if (stream.size() == 0) {
            firstNs = unixNs;
        }
        const TimeNs t = unixNs - firstNs;
        if (stream.size() > 0 && t <= stream.time.back()) {
            throw FormatError("the time stamp does not increase from the previous sample.", file,
                              cursor.lineNumber(), Error::Where::Line);
        }
        stream.time.push_back(t);
        stream.acc.emplace_back(v[1], v[2], v[3]);
        stream.gyr.emplace_back(v[4] * kRadPerDeg, v[5] * kRadPerDeg, v[6] * kRadPerDeg);
    }
    if (stream.size() == 0) {
        throw FormatError("the export has its header rows but no samples.", file, 3,
                          Error::Where::Line);
    }
    recording.clockStartNs = firstNs;
    if (stream.size() > 1) {
        const double spanS = toSeconds(stream.time.back());
        recording.nominalRateHz = static_cast<double>(stream.size() - 1) / spanS;
    }
    recording.physical = std::move(stream);
    return recording;
}

} // namespace inertialab
