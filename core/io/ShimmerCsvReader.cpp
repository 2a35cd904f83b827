#include "core/io/ShimmerCsvReader.h"

#include "core/Error.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace inertialab {
namespace {

constexpr std::size_t kFieldCount = ShimmerCsvReader::kColumns.size();

std::string lowerTrimmed(std::string_view s)
{
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
        s.remove_prefix(1);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
        s.remove_suffix(1);
    }
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

/// The line's comma-separated names, each without case or surrounding spaces, joined by
/// commas: " Timestamp , accel_x" is "timestamp,accel_x".
std::string normalizedNames(std::string_view line)
{
    std::string out;
    for (std::size_t begin = 0;;) {
        const std::size_t comma = line.find(',', begin);
        out += lowerTrimmed(
            line.substr(begin, comma == std::string_view::npos ? comma : comma - begin));
        if (comma == std::string_view::npos) {
            return out;
        }
        out += ',';
        begin = comma + 1;
    }
}

std::size_t countFields(std::string_view line)
{
    return static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

std::string excerpt(std::string_view s)
{
    constexpr std::size_t kMaxShown = 40;
    if (s.size() > kMaxShown) {
        return "'" + std::string(s.substr(0, kMaxShown)) + "...'";
    }
    return "'" + std::string(s) + "'";
}

[[noreturn]] void failFieldCount(const TextFile::LineCursor& cursor,
                                 const std::filesystem::path& file)
{
    const std::size_t found = countFields(cursor.line());
    std::string sentence =
        "expected " + std::to_string(kFieldCount) +
        " comma-separated values (timestamp, accel x/y/z, gyro x/y/z) but found " +
        std::to_string(found) + ".";
    if (cursor.lineUnterminated() && found < kFieldCount) {
        sentence += " The last line is incomplete; the recording may have been cut off.";
    }
    throw FormatError(sentence, file, cursor.lineNumber(), Error::Where::Line);
}

} // namespace

std::string ShimmerCsvReader::header()
{
    std::string h;
    for (std::string_view c : kColumns) {
        h += (h.empty() ? "" : ",") + std::string(c);
    }
    return h;
}

int ShimmerCsvReader::score(const std::filesystem::path& file, std::string_view head) const
{
    const std::string firstLine = normalizedNames(head.substr(0, head.find('\n')));
    if (firstLine.rfind("timestamp,accel_x", 0) == 0) {
        return 100;
    }
    std::string ext = lowerTrimmed(file.extension().string());
    return ext == ".csv" ? 10 : 0;
}

NodeRecording ShimmerCsvReader::read(const std::filesystem::path& file) const
{
    NodeRecording recording;
    recording.file = file;
    recording.format = name();
    recording.fileUnits = "ADC counts";
    recording.raw = parse(TextFile::readAll(file), file, &recording.cutOffLine);
    return recording;
}

RawStream ShimmerCsvReader::parse(std::string_view text, const std::filesystem::path& file,
                                  std::int64_t* cutOffLine)
{
    constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF"; // spreadsheet tools add it on export
    if (text.substr(0, kUtf8Bom.size()) == kUtf8Bom) {
        text.remove_prefix(kUtf8Bom.size());
    }
    TextFile::LineCursor cursor(text);
    if (!cursor.next() || (cursor.line().empty() && !cursor.next())) {
        throw FormatError("the file is empty; expected the header line '" + header() +
                              "' followed by one line per sample.",
                          file, 1, Error::Where::Line);
    }
    if (normalizedNames(cursor.line()) != header()) {
        // Compare column by column so the message names what is wrong.
        std::string headerText(cursor.line());
        throw FormatError("expected the header '" + header() + "' but found " +
                              excerpt(headerText) + " (" + std::to_string(countFields(headerText)) +
                              " columns).",
                          file, cursor.lineNumber(), Error::Where::Line);
    }

    RawStream stream;
    // Reserve from the byte count: a sample line is at least 14 bytes ("0,0,0,0,0,0,0\n").
    const std::size_t estimate = text.size() / 28 + 16;
    stream.counter.reserve(estimate);
    stream.adc.reserve(estimate);

    while (cursor.next()) {
        const std::string_view line = cursor.line();
        if (line.empty()) {
            continue; // blank lines (e.g. trailing ones) carry no sample
        }
        if (cutOffLine != nullptr && cursor.lineUnterminated() && stream.size() > 0 &&
            (countFields(line) < kFieldCount || line.back() == ',')) {
            // The logger stopped mid-line (its battery died): the normal end of a field
            // recording, not damage. The samples before it are whole.
            *cutOffLine = cursor.lineNumber();
            break;
        }
        std::array<std::uint32_t, kFieldCount> values{};
        const char* p = line.data();
        const char* const end = line.data() + line.size();
        for (std::size_t field = 0; field < kFieldCount; ++field) {
            const char* fieldEnd = std::find(p, end, ',');
            if (fieldEnd == end && field + 1 < kFieldCount) {
                failFieldCount(cursor, file);
            }
            if (fieldEnd != end && field + 1 == kFieldCount) {
                failFieldCount(cursor, file);
            }
            const char* numberBegin = p;
            const char* numberEnd = fieldEnd;
            while (numberBegin < numberEnd && *numberBegin == ' ') {
                ++numberBegin;
            }
            while (numberEnd > numberBegin && numberEnd[-1] == ' ') {
                --numberEnd;
            }
            auto [ptr, ec] = std::from_chars(numberBegin, numberEnd, values[field]);
            if (ec != std::errc() || ptr != numberEnd || numberBegin == numberEnd) {
                const std::string cell(p, fieldEnd);
                throw FormatError("the " + std::string(kColumns[field]) + " value " +
                                      excerpt(cell) + " is not a whole number of counts.",
                                  file, cursor.lineNumber(), Error::Where::Line);
            }
            const std::uint32_t limit = field == 0 ? 65535U : kAdcMax;
            if (values[field] > limit) {
                throw FormatError("the " + std::string(kColumns[field]) + " value " +
                                      std::to_string(values[field]) + " is outside " +
                                      (field == 0 ? "the 16-bit counter range 0..65535."
                                                  : "the 12-bit ADC range 0..4095."),
                                  file, cursor.lineNumber(), Error::Where::Line);
            }
            p = fieldEnd == end ? end : fieldEnd + 1;
        }
        stream.counter.push_back(static_cast<std::uint16_t>(values[0]));
        AdcSample sample;
        for (std::size_t c = 0; c < kChannelCount; ++c) {
            sample[c] = static_cast<std::uint16_t>(values[c + 1]);
        }
        stream.adc.push_back(sample);
    }
    if (stream.size() == 0) {
        throw FormatError("the file has the header line but no samples.", file, 1,
                          Error::Where::Line);
    }
    return stream;
}

} // namespace inertialab
