#include "core/annotate/AnnotationCsv.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/TextFile.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

namespace inertialab {
namespace {

constexpr std::array<const char*, 9> kColumns = {"id",   "tier",   "label",   "begin_s", "end_s",
                                                 "text", "author", "created", "modified"};

std::string quoted(const std::string& field)
{
    if (field.find_first_of(",\"\r\n") == std::string::npos) {
        return field;
    }
    std::string out = "\"";
    for (const char c : field) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

std::string seconds(TimeNs t)
{
    // Integer arithmetic, so that the text holds the exact nanosecond.
    const TimeNs whole = t / kNanosPerSecond;
    const TimeNs frac = std::abs(t % kNanosPerSecond);
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%s%lld.%09lld", (t < 0 && whole == 0) ? "-" : "",
                  static_cast<long long>(whole), static_cast<long long>(frac));
    return buffer;
}

/// Seconds with up to nine decimals to ns ("-12.5", "3", "0.000000001"); nullopt when it is not
/// such a number or lies beyond 100 years.
std::optional<TimeNs> parseSeconds(const std::string& text)
{
    std::string_view s = text;
    const bool negative = !s.empty() && s.front() == '-';
    if (negative) {
        s.remove_prefix(1);
    }
    const std::size_t dot = s.find('.');
    const std::string_view wholePart = s.substr(0, dot);
    const std::string_view fracPart = dot == std::string_view::npos ? "" : s.substr(dot + 1);
    auto digits = [](std::string_view d) {
        return std::all_of(d.begin(), d.end(), [](char c) { return c >= '0' && c <= '9'; });
    };
    constexpr std::size_t kMaxWholeDigits = 10; // 100 years is 3.2e9 s
    if (wholePart.empty() || wholePart.size() > kMaxWholeDigits || fracPart.size() > 9 ||
        !digits(wholePart) || !digits(fracPart) ||
        (dot != std::string_view::npos && fracPart.empty())) {
        return std::nullopt;
    }
    long long whole = 0;
    std::from_chars(wholePart.data(), wholePart.data() + wholePart.size(), whole);
    if (whole > 100LL * 366 * 86400) {
        return std::nullopt;
    }
    long long frac = 0;
    if (!fracPart.empty()) {
        std::from_chars(fracPart.data(), fracPart.data() + fracPart.size(), frac);
        for (std::size_t i = fracPart.size(); i < 9; ++i) {
            frac *= 10;
        }
    }
    const TimeNs t = whole * kNanosPerSecond + frac;
    return negative ? -t : t;
}

/// Rows of RFC 4180 fields, each with the line it starts on.
struct Row {
    std::vector<std::string> fields;
    std::int64_t line = 0;
};

std::vector<Row> parseCsv(const std::string& text, const std::filesystem::path& file)
{
    std::vector<Row> rows;
    Row row{{}, 1};
    std::string field;
    bool inQuotes = false;
    bool quotedField = false;
    std::int64_t line = 1;
    auto endField = [&] {
        row.fields.push_back(std::move(field));
        field.clear();
        quotedField = false;
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inQuotes) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                inQuotes = false;
            } else {
                line += c == '\n' ? 1 : 0;
                field += c;
            }
        } else if (c == '"' && field.empty() && !quotedField) {
            inQuotes = quotedField = true;
        } else if (c == ',') {
            endField();
        } else if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
                ++i;
            }
            endField();
            rows.push_back(std::move(row));
            row = Row{{}, ++line};
        } else {
            field += c;
        }
    }
    if (inQuotes) {
        throw FormatError("a quoted field opened on this line is never closed.", file, row.line,
                          Error::Where::Line);
    }
    if (!field.empty() || !row.fields.empty()) {
        endField();
        rows.push_back(std::move(row));
    }
    return rows;
}

} // namespace

std::string AnnotationCsv::write(const AnnotationSet& set)
{
    std::string out;
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
        out += std::string(i > 0 ? "," : "") + kColumns[i];
    }
    out += "\n";
    for (const Annotation& a : set.annotations()) {
        out += quoted(a.id) + "," + quoted(a.tier) + "," + quoted(a.label) + "," +
               seconds(a.begin) + "," + seconds(a.end) + "," + quoted(a.text) + "," +
               quoted(a.author) + "," + quoted(a.created) + "," + quoted(a.modified) + "\n";
    }
    return out;
}

void AnnotationCsv::save(const AnnotationSet& set, const std::filesystem::path& file)
{
    AtomicFile::write(file, write(set));
}

void AnnotationCsv::read(const std::filesystem::path& file, AnnotationSet& into)
{
    std::string text = TextFile::readAll(file);
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) {
        text.erase(0, 3); // the UTF-8 byte-order mark spreadsheets write
    }
    const std::vector<Row> rows = parseCsv(text, file);
    if (rows.empty()) {
        throw FormatError("the file is empty; expected the header id,tier,label,begin_s,end_s,...",
                          file, 1, Error::Where::Line);
    }
    // Columns by name, so that a spreadsheet may reorder them; text and later are optional.
    std::array<int, kColumns.size()> at{};
    at.fill(-1);
    const std::vector<std::string>& header = rows.front().fields;
    for (std::size_t c = 0; c < header.size(); ++c) {
        for (std::size_t k = 0; k < kColumns.size(); ++k) {
            if (header[c] == kColumns[k]) {
                at[k] = static_cast<int>(c);
            }
        }
    }
    for (std::size_t k = 1; k <= 4; ++k) {
        if (at[k] < 0) {
            throw FormatError(std::string("the header has no column ") + kColumns[k] +
                                  "; expected id,tier,label,begin_s,end_s,text,author,created,"
                                  "modified.",
                              file, 1, Error::Where::Line);
        }
    }
    AnnotationSet staged = into; // nothing is added unless every row reads
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const Row& row = rows[r];
        if (std::all_of(row.fields.begin(), row.fields.end(),
                        [](const std::string& f) { return f.empty(); })) {
            continue; // a blank line, or one of commas only
        }
        auto field = [&](std::size_t k) -> std::string {
            return at[k] >= 0 && static_cast<std::size_t>(at[k]) < row.fields.size()
                       ? row.fields[static_cast<std::size_t>(at[k])]
                       : std::string();
        };
        Annotation a;
        a.id = field(0);
        a.tier = field(1);
        a.label = field(2);
        const auto begin = parseSeconds(field(3));
        const auto end = parseSeconds(field(4));
        if (!begin || !end) {
            throw FormatError("begin_s and end_s should be seconds such as 12.345 (found \"" +
                                  field(3) + "\" and \"" + field(4) + "\").",
                              file, row.line, Error::Where::Line);
        }
        a.begin = *begin;
        a.end = *end;
        a.text = field(5);
        a.author = field(6);
        a.created = field(7);
        a.modified = field(8);
        try {
            staged.add(a);
        } catch (const Error& e) {
            throw FormatError(e.sentence(), file, row.line, Error::Where::Line);
        }
    }
    into = std::move(staged);
}

} // namespace inertialab
