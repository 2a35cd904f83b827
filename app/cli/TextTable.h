#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace inertialab::cli {

/// A plain-text table for terminal output: columns padded to their widest cell, numbers
/// right-aligned.
class TextTable {
public:
    explicit TextTable(std::vector<std::string> header);
    void addRow(std::vector<std::string> row);
    void print(std::ostream& out) const;

    /// Fixed-point formatting helper for cells.
    static std::string number(double value, int decimals);

private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

} // namespace inertialab::cli
