#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <string>

namespace inertialab::cli {

/// Like CLI::PositiveNumber, but its message is a sentence: CLI11's names the range up to the
/// largest double, all 309 digits of it.
inline CLI::Validator positiveNumber()
{
    return {[](const std::string& text) -> std::string {
                double value = 0;
                const auto [end, ec] =
                    std::from_chars(text.data(), text.data() + text.size(), value);
                if (ec == std::errc() && end == text.data() + text.size() && std::isfinite(value) &&
                    value > 0) {
                    return {};
                }
                return "expected a number greater than 0, not " + text;
            },
            "POSITIVE"};
}

} // namespace inertialab::cli
