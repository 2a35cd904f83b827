#include "core/io/GenericCsvReader.h"

#include "core/Error.h"
#include "core/io/CsvCells.h"
#include "core/io/TextFile.h"

#include <cmath>
#include <numbers>

namespace inertialab {
namespace {

double nsPer(CsvTimeUnit unit)
{
    switch (unit) {
    case CsvTimeUnit::Seconds: return 1e9;
    case CsvTimeUnit::Milliseconds: return 1e6;
    case CsvTimeUnit::Microseconds: return 1e3;
    case CsvTimeUnit::Nanoseconds: return 1.0;
    }
    return 1e9;
}

/// A time cell in ns. Whole numbers are scaled exactly (a Unix time in ns does not fit a
/// double's 53 bits); others go through a double (0.2 us at Unix seconds).
bool timeNs(std::string_view cell, const CsvLayout& layout, double& ns, std::int64_t& exact,
            bool& isExact)
{
    std::int64_t whole = 0;
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), whole);
    const auto scale = static_cast<std::int64_t>(nsPer(layout.timeUnit));
    if (!cell.empty() && ec == std::errc() && end == cell.data() + cell.size() &&
        std::abs(whole) < INT64_MAX / scale) {
        exact = whole * scale;
        isExact = true;
        ns = static_cast<double>(exact);
        return true;
    }
    double v = 0.0;
    if (!csv::number(cell, layout.decimalComma, v) || std::abs(v * nsPer(layout.timeUnit)) > 9e18) {
        return false;
    }
    ns = v * nsPer(layout.timeUnit);
    isExact = false;
    return true;
}

/// Resolves the layout's columns against the file's names (or numbers).
std::size_t indexOf(const CsvColumn& column, const std::vector<std::string_view>& names,
                    const std::filesystem::path& file, std::int64_t line)
{
    if (column.number > 0) {
        return column.number - 1;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == column.name) {
            return i;
        }
    }
    throw FormatError("has no column named '" + column.name + "' in its row of names.", file, line,
                      Error::Where::Line);
}

} // namespace

int GenericCsvReader::score(const std::filesystem::path& /*file*/, std::string_view head) const
{
    // The head may end mid-row: judge its whole lines only.
    const std::size_t lastNewline = head.rfind('\n');
    const std::string_view whole =
        lastNewline == std::string_view::npos ? head : head.substr(0, lastNewline + 1);
    const CsvLayoutGuess guess = CsvLayoutGuess::of(whole);
    if (guess.layout) {
        return 50;
    }
    return guess.problem.rfind("no row of at least six numbers", 0) == 0 ? 0 : 5;
}

NodeRecording GenericCsvReader::read(const std::filesystem::path& file) const
{
    return parse(TextFile::readAll(file), file);
}

NodeRecording GenericCsvReader::parse(std::string_view text, const std::filesystem::path& file)
{
    const CsvLayoutGuess guess = CsvLayoutGuess::of(text);
    if (!guess.layout) {
        throw FormatError("is a CSV file InertiaLab cannot read unaided: " + guess.problem, file);
    }
    return parse(text, file, *guess.layout);
}

NodeRecording GenericCsvReader::parse(std::string_view text, const std::filesystem::path& file,
                                      const CsvLayout& layout)
{
    TextFile::LineCursor cursor(text);
    std::vector<std::string_view> names;
    for (std::size_t i = 0; i < layout.headerLine; ++i) {
        if (!cursor.next()) {
            throw FormatError("ends before its row of names (line " +
                                  std::to_string(layout.headerLine) + ").",
                              file);
        }
    }
    const std::int64_t namesLine = cursor.lineNumber();
    if (layout.headerLine > 0) {
        names = csv::cells(cursor.line(), layout.delimiter);
    }
    const std::array<std::size_t, 3> acc = {indexOf(layout.acc[0], names, file, namesLine),
                                            indexOf(layout.acc[1], names, file, namesLine),
                                            indexOf(layout.acc[2], names, file, namesLine)};
    const std::array<std::size_t, 3> gyr = {indexOf(layout.gyr[0], names, file, namesLine),
                                            indexOf(layout.gyr[1], names, file, namesLine),
                                            indexOf(layout.gyr[2], names, file, namesLine)};
    // (A plain index and a flag: GCC 12 took an optional's value for uninitialized here.)
    const bool timed = layout.time.has_value();
    const std::size_t timeIndex = timed ? indexOf(*layout.time, names, file, namesLine) : 0;
    std::size_t needed = std::max({acc[0], acc[1], acc[2], gyr[0], gyr[1], gyr[2]}) + 1;
    if (timed) {
        needed = std::max(needed, timeIndex + 1);
    }
    auto label = [&](std::size_t index) {
        return index < names.size() ? "'" + std::string(names[index]) + "'"
                                    : "column " + std::to_string(index + 1);
    };

    const double accScale =
        layout.accUnit == CsvAccelUnit::StandardGravity ? kStandardGravity : 1.0;
    const double gyrScale =
        layout.gyrUnit == CsvGyroUnit::DegreesPerSecond ? std::numbers::pi / 180.0 : 1.0;
    const double periodNs = layout.time ? 0.0 : 1e9 / layout.rateHz;

    NodeRecording recording;
    recording.file = file;
    recording.format = "CSV";
    recording.fileUnits =
        std::string(layout.accUnit == CsvAccelUnit::StandardGravity ? "g" : "m/s^2") + ", " +
        (layout.gyrUnit == CsvGyroUnit::DegreesPerSecond ? "deg/s" : "rad/s");
    CalibratedStream stream;
    stream.reserve(text.size() / 60 + 16);
    double firstNs = 0.0;
    std::int64_t firstExact = 0;
    bool exactTimes = true;
    // A wrapping counter (layout.timeWrap) adds one wrap each time it falls back.
    const double unitNs = layout.timeUnit == CsvTimeUnit::Seconds        ? 1e9
                          : layout.timeUnit == CsvTimeUnit::Milliseconds ? 1e6
                          : layout.timeUnit == CsvTimeUnit::Microseconds ? 1e3
                                                                         : 1.0;
    const auto wrapNs = static_cast<TimeNs>(std::llround(layout.timeWrap * unitNs));
    TimeNs wrapped = 0;
    while (cursor.next()) {
        if (cursor.line().find_first_not_of(" \t\r") == std::string_view::npos) {
            continue;
        }
        const auto cells = csv::cells(cursor.line(), layout.delimiter);
        if (cells.size() < needed) {
            if (cursor.lineUnterminated() && stream.size() > 0) {
                recording.cutOffLine = cursor.lineNumber(); // a battery died mid-row
                break;
            }
            throw FormatError("expected at least " + std::to_string(needed) + " values but found " +
                                  std::to_string(cells.size()) + ".",
                              file, cursor.lineNumber(), Error::Where::Line);
        }
        std::array<double, 6> v{};
        for (std::size_t k = 0; k < 6; ++k) {
            const std::size_t index = k < 3 ? acc[k] : gyr[k - 3];
            if (!csv::number(cells[index], layout.decimalComma, v[k])) {
                if (cursor.lineUnterminated() && stream.size() > 0) {
                    recording.cutOffLine = cursor.lineNumber();
                    break;
                }
                throw FormatError("the " + label(index) + " value '" + std::string(cells[index]) +
                                      "' is not a number.",
                                  file, cursor.lineNumber(), Error::Where::Line);
            }
        }
        if (recording.cutOffLine > 0) {
            break;
        }
        TimeNs t = 0;
        if (timed) {
            double ns = 0.0;
            std::int64_t exact = 0;
            bool isExact = false;
            if (!timeNs(cells[timeIndex], layout, ns, exact, isExact)) {
                throw FormatError("the time " + label(timeIndex) + " value '" +
                                      std::string(cells[timeIndex]) + "' is not a number.",
                                  file, cursor.lineNumber(), Error::Where::Line);
            }
            if (stream.size() == 0) {
                firstNs = ns;
                firstExact = exact;
            }
            exactTimes = exactTimes && isExact;
            t = (exactTimes ? exact - firstExact : std::llround(ns - firstNs)) + wrapped;
            if (wrapNs > 0 && stream.size() > 0 && stream.time.back() - t > wrapNs / 2) {
                wrapped += wrapNs;
                t += wrapNs;
            }
            if (stream.size() > 0 && t <= stream.time.back()) {
                throw FormatError("the time does not increase from the previous sample.", file,
                                  cursor.lineNumber(), Error::Where::Line);
            }
        } else {
            t = std::llround(static_cast<double>(stream.size()) * periodNs);
        }
        stream.time.push_back(t);
        stream.acc.emplace_back(v[0] * accScale, v[1] * accScale, v[2] * accScale);
        stream.gyr.emplace_back(v[3] * gyrScale, v[4] * gyrScale, v[5] * gyrScale);
    }
    if (stream.size() < 2) {
        throw FormatError("holds " + std::to_string(stream.size()) +
                              " samples; a recording needs at least two.",
                          file);
    }
    const double spanS = toSeconds(stream.time.back());
    recording.nominalRateHz =
        layout.time ? static_cast<double>(stream.size() - 1) / spanS : layout.rateHz;
    if (recording.nominalRateHz < 1.0 || recording.nominalRateHz > 10000.0) {
        throw FormatError("its time column gives " + std::to_string(recording.nominalRateHz) +
                              " samples a second; a node samples at 1 to 10000 Hz, so the "
                              "time's unit is likely not " +
                              (layout.timeUnit == CsvTimeUnit::Seconds        ? "s"
                               : layout.timeUnit == CsvTimeUnit::Milliseconds ? "ms"
                               : layout.timeUnit == CsvTimeUnit::Microseconds ? "us"
                                                                              : "ns") +
                              ".",
                          file);
    }
    // A time from the Unix epoch (after 2001) is kept: it places the node on a shared clock.
    const double startNs = exactTimes ? static_cast<double>(firstExact) : firstNs;
    if (layout.time && startNs > 1e18) {
        recording.clockStartNs = exactTimes ? firstExact : std::llround(firstNs);
    }
    recording.physical = std::move(stream);
    return recording;
}

} // namespace inertialab
