#pragma once

#include <array>
#include <charconv>
#include <string>
#include <string_view>

namespace inertialab {

/// Appends v with `decimals` places: std::to_chars, fast and locale-free, as every export
/// writes its numbers ("nan" where it cannot).
inline void appendFixed(std::string& out, double v, int decimals)
{
    std::array<char, 64> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v,
                                         std::chars_format::fixed, decimals);
    out.append(ec == std::errc() ? std::string_view(buffer.data(), end - buffer.data())
                                 : std::string_view("nan"));
}

} // namespace inertialab
