#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace inertialab::csv {

/// A line's cells between `delimiter`s, each trimmed of spaces and of one pair of quotes.
inline std::vector<std::string_view> cells(std::string_view line, char delimiter)
{
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = line.find(delimiter, start);
        std::string_view cell =
            line.substr(start, end == std::string_view::npos ? end : end - start);
        while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) {
            cell.remove_prefix(1);
        }
        while (!cell.empty() &&
               (cell.back() == ' ' || cell.back() == '\t' || cell.back() == '\r')) {
            cell.remove_suffix(1);
        }
        if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
            cell = cell.substr(1, cell.size() - 2);
        }
        out.push_back(cell);
        if (end == std::string_view::npos) {
            break;
        }
        start = end + 1;
    }
    // Some loggers end every row with the delimiter; the empty cell after it is no column.
    if (out.size() > 1 && out.back().empty()) {
        out.pop_back();
    }
    return out;
}

/// A finite number in C locale notation, or with a decimal comma when `decimalComma`.
inline bool number(std::string_view cell, bool decimalComma, double& value)
{
    std::string swapped;
    if (decimalComma && cell.find(',') != std::string_view::npos) {
        swapped.assign(cell);
        for (char& c : swapped) {
            c = c == ',' ? '.' : c;
        }
        cell = swapped;
    }
    if (!cell.empty() && cell.front() == '+') {
        cell.remove_prefix(1);
    }
    const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
    return !cell.empty() && ec == std::errc() && end == cell.data() + cell.size() &&
           std::isfinite(value);
}

} // namespace inertialab::csv
