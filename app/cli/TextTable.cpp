#include "app/cli/TextTable.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>

namespace inertialab::cli {
namespace {

bool looksNumeric(const std::string& s)
{
    return !s.empty() && (std::isdigit(static_cast<unsigned char>(s.front())) != 0 ||
                          ((s.front() == '-' || s.front() == '+') && s.size() > 1));
}

} // namespace

TextTable::TextTable(std::vector<std::string> header)
    : header_(std::move(header))
{
}

void TextTable::addRow(std::vector<std::string> row)
{
    row.resize(header_.size());
    rows_.push_back(std::move(row));
}

std::string TextTable::number(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

void TextTable::print(std::ostream& out) const
{
    std::vector<std::size_t> width(header_.size());
    for (std::size_t c = 0; c < header_.size(); ++c) {
        width[c] = header_[c].size();
        for (const auto& row : rows_) {
            width[c] = std::max(width[c], row[c].size());
        }
    }
    auto line = [&](const std::vector<std::string>& cells, bool isHeader) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
            const bool right = !isHeader && looksNumeric(cells[c]);
            out << (c == 0 ? "" : "  ") << (right ? std::right : std::left)
                << std::setw(static_cast<int>(width[c])) << cells[c];
        }
        out << std::left << '\n';
    };
    line(header_, true);
    std::size_t total = 0;
    for (std::size_t w : width) {
        total += w + 2;
    }
    out << std::string(total > 2 ? total - 2 : 0, '-') << '\n';
    for (const auto& row : rows_) {
        line(row, false);
    }
}

} // namespace inertialab::cli
